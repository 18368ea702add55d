#pragma once

#include <QElapsedTimer>
#include <QWidget>

#include "core/survey/survey.h"

class QLabel;
class QSpinBox;

namespace rivage {

class ImageCanvas;

// The coarse-alignment ground truth (paper §5.4): a frame of the reference beside a frame of
// the target, which starts at the frame closest by GPS and compass (CoarseStartFrame); the
// person scrolls the target (Left/Right or comma/period, the wheel over it; Shift: 10
// frames) to the best match and confirms with Enter, which reports the label and moves the
// reference on by the step. Up/Down move the reference without labelling.
class CoarseTruthPanel : public QWidget {
  Q_OBJECT

 public:
  explicit CoarseTruthPanel(QWidget* parent = nullptr);

  // The two surveys (kept by the caller while shown) and the reference frame to start at;
  // null surveys clear the panel.
  void setSurveys(const Survey* reference, const Survey* target, int reference_frame);
  int referenceFrame() const { return reference_frame_; }
  int targetFrame() const { return target_frame_; }
  int startFrame() const { return start_frame_; }
  void setTargetFrame(int frame);
  void setReferenceFrame(int frame);  // the target goes back to its start frame
  // Confirms the current target frame (as Enter does).
  void confirm();
  void setWritable(bool writable);
  void setCount(int labels);  // coarse-truth labels of this pair of surveys so far
  QString statusText() const;

 signals:
  // Indices into the surveys' frames; seconds since the reference frame was shown.
  void confirmed(int reference_frame, int target_frame, int start_frame, double seconds);

 protected:
  void keyPressEvent(QKeyEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void Show();

  const Survey* reference_ = nullptr;
  const Survey* target_ = nullptr;
  int reference_frame_ = -1, target_frame_ = -1, start_frame_ = -1;
  ImageCanvas* reference_view_;
  ImageCanvas* target_view_;
  QLabel* status_;
  QLabel* count_;
  QSpinBox* step_;
  QElapsedTimer shown_;
  bool writable_ = true;
};

}  // namespace rivage
