#include "widgets/tasks/task_progress_widget.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

#include "widgets/tasks/task_manager.h"

namespace rivage {

TaskProgressWidget::TaskProgressWidget(TaskManager* manager, QWidget* parent)
    : QWidget(parent),
      label_(new QLabel(this)),
      bar_(new QProgressBar(this)),
      cancel_(new QToolButton(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(label_);
  layout->addWidget(bar_);
  layout->addWidget(cancel_);
  bar_->setRange(0, 1000);
  bar_->setMaximumWidth(200);
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(tr("Stop the running work"));
  connect(cancel_, &QToolButton::clicked, manager, &TaskManager::cancelAll);
  connect(manager, &TaskManager::progressChanged, this,
          [this](const QString& description, double fraction) {
            label_->setText(description);
            bar_->setValue(static_cast<int>(fraction * 1000.0));
          });
  connect(manager, &TaskManager::activeCountChanged, this,
          [this](int count) { setVisible(count > 0); });
  setVisible(false);
}

}  // namespace rivage
