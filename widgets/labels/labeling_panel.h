#pragma once

#include <QWidget>

class QLabel;
class QPushButton;

namespace rivage {

class LabelingSession;

// The labelling controls beside the viewers: the pair shown, its label, the live shares of
// precise / coarse / misaligned, one button per label and undo/redo. watch() routes a
// viewer's keys through the session first (g, c, b, Space, undo, redo), so they label the
// pair whichever view has the focus.
class LabelingPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LabelingPanel(LabelingSession* session, QWidget* parent = nullptr);
  void watch(QWidget* widget);
  // The status lines, for tests and screenshots.
  QString pairText() const;
  QString sharesText() const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void Update();

  LabelingSession* session_;
  QLabel* pair_;
  QLabel* shares_;
  QLabel* error_;
};

}  // namespace rivage
