#include "widgets/tasks/jobs_panel.h"

#include <QHeaderView>
#include <QProgressBar>
#include <QPushButton>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <cmath>

namespace rivage {

QString FormatDuration(double seconds) {
  if (!(seconds >= 0)) return QStringLiteral("—");
  const long s = std::lround(seconds);
  if (s < 60) return JobsPanel::tr("%1 s").arg(s);
  if (s < 3600) return JobsPanel::tr("%1 min %2 s").arg(s / 60).arg(s % 60);
  return JobsPanel::tr("%1 h %2 min").arg(s / 3600).arg((s % 3600) / 60);
}

namespace {

QString StateText(JobRow::State state) {
  switch (state) {
    case JobRow::State::kQueued:
      return JobsPanel::tr("queued");
    case JobRow::State::kRunning:
      return JobsPanel::tr("running");
    case JobRow::State::kDone:
      return JobsPanel::tr("done");
    case JobRow::State::kFailed:
      return JobsPanel::tr("failed");
    case JobRow::State::kCancelled:
      return JobsPanel::tr("cancelled");
  }
  return {};
}

}  // namespace

JobsPanel::JobsPanel(QWidget* parent) : QWidget(parent), tree_(new QTreeWidget(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(tree_, 1);
  auto* clear = new QPushButton(tr("Clear finished"), this);
  clear->setToolTip(tr("Remove finished, failed and cancelled tasks from the list"));
  layout->addWidget(clear, 0, Qt::AlignRight);
  connect(clear, &QPushButton::clicked, this, &JobsPanel::clearFinished);
  tree_->setColumnCount(kColumns);
  tree_->setHeaderLabels(
      {tr("Task"), tr("State"), tr("Progress"), tr("Elapsed / left"), tr("Error")});
  tree_->setRootIsDecorated(false);
  tree_->setUniformRowHeights(true);
  tree_->header()->setSectionResizeMode(kName, QHeaderView::ResizeToContents);
  tree_->header()->setStretchLastSection(true);
  tree_->setColumnWidth(kProgress, 190);
}

const JobRow* JobsPanel::job(qint64 id) const {
  auto it = rows_.find(id);
  return it == rows_.end() ? nullptr : &it->job;
}

void JobsPanel::setJob(const JobRow& job) {
  Row& row = rows_[job.id];
  if (row.item == nullptr) {
    row.item = new QTreeWidgetItem(tree_);
    auto* cell = new QWidget;
    auto* layout = new QHBoxLayout(cell);
    layout->setContentsMargins(2, 1, 2, 1);
    auto* bar = new QProgressBar;
    bar->setRange(0, 1000);
    bar->setObjectName(QStringLiteral("bar"));
    auto* cancel = new QToolButton;
    cancel->setObjectName(QStringLiteral("cancel"));
    cancel->setText(tr("Cancel"));
    cancel->setToolTip(tr("Stop this task"));
    const qint64 id = job.id;
    connect(cancel, &QToolButton::clicked, this, [this, id] { emit cancelRequested(id); });
    layout->addWidget(bar, 1);
    layout->addWidget(cancel);
    tree_->setItemWidget(row.item, kProgress, cell);
  }
  row.job = job;
  QTreeWidgetItem* item = row.item;
  item->setText(kName, job.name);
  item->setText(kState, StateText(job.state));
  item->setText(kTime, job.finished() ? FormatDuration(job.elapsed_s)
                                      : FormatDuration(job.elapsed_s) + QStringLiteral(" / ") +
                                            FormatDuration(job.eta_s));
  item->setText(kError, job.error);
  item->setToolTip(kError, job.error);
  item->setForeground(kState, job.state == JobRow::State::kFailed
                                  ? QColor(200, 30, 30)
                                  : tree_->palette().text().color());
  QWidget* cell = tree_->itemWidget(item, kProgress);
  auto* bar = cell->findChild<QProgressBar*>(QStringLiteral("bar"));
  bar->setValue(static_cast<int>(std::lround(job.progress * 1000)));
  cell->findChild<QToolButton*>(QStringLiteral("cancel"))->setEnabled(!job.finished());
}

void JobsPanel::clearFinished() {
  for (auto it = rows_.begin(); it != rows_.end();) {
    if (it->job.finished()) {
      delete it->item;
      it = rows_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace rivage
