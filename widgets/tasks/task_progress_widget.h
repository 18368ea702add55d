#pragma once

#include <QWidget>

class QLabel;
class QProgressBar;
class QToolButton;

namespace rivage {

class TaskManager;

// The one progress display of the window (status bar): what runs, how far, and Cancel.
// Hidden while nothing runs.
class TaskProgressWidget : public QWidget {
  Q_OBJECT

 public:
  explicit TaskProgressWidget(TaskManager* manager, QWidget* parent = nullptr);
  QProgressBar* bar() const { return bar_; }

 private:
  QLabel* label_;
  QProgressBar* bar_;
  QToolButton* cancel_;
};

}  // namespace rivage
