#pragma once

#include <QImage>
#include <QStringList>
#include <QTimer>
#include <vector>

#include "widgets/viewers/image_canvas.h"

namespace rivage {

// The blink comparator (the paper's 500 ms flicker, DS9's blink): a set of images of the same
// place (a registered pair, or a time-lapse of several surveys) shown one after the other at
// an adjustable period, or combined as their difference, a blend, or a reveal (swipe) split.
// Space flips by hand (and pauses); P resumes. Left/Right and PageUp/PageDown ask for the
// previous/next pair (the window decides what that is).
class FlickerView : public ImageCanvas {
  Q_OBJECT

 public:
  enum class Mode { kFlicker = 0, kDifference = 1, kBlend = 2, kSwipe = 3 };
  static constexpr int kMinPeriodMs = 50;
  static constexpr int kMaxPeriodMs = 2000;
  static constexpr int kDefaultPeriodMs = 500;

  explicit FlickerView(QWidget* parent = nullptr);

  // The images to blink, all of the same place; shown at the size of the first. `labels` name
  // each (survey and frame). Keeps the phase when the count is unchanged (next pair).
  void setImages(const std::vector<QImage>& images, const QStringList& labels);
  int count() const { return static_cast<int>(images_.size()); }
  const QImage& shownImage() const;
  int phase() const { return phase_; }
  Mode mode() const { return mode_; }
  int periodMs() const { return timer_.interval(); }
  bool playing() const { return timer_.isActive(); }
  double blend() const { return blend_; }
  double swipe() const { return swipe_; }

 public slots:
  void setPhase(int phase);
  void flip();  // next image, and pause: the user flips by hand
  void setPlaying(bool playing);
  void togglePlaying() { setPlaying(!playing()); }
  void setPeriodMs(int ms);  // clamped to [kMinPeriodMs, kMaxPeriodMs]
  void setMode(Mode mode);
  void setBlend(double alpha);  // the second image's weight in [0, 1]
  void setSwipe(double x);      // the split's position across the image in [0, 1]

 signals:
  void phaseChanged(int phase);
  void playingChanged(bool playing);
  void nextRequested();
  void previousRequested();

 protected:
  void paintImage(QPainter& painter, const QRectF& target) override;
  void paintOverlay(QPainter& painter) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void advance();
  int otherIndex() const;  // what difference/blend/swipe compare the first image with

  std::vector<QImage> images_;
  std::vector<QPixmap> pixmaps_;
  QStringList labels_;
  QTimer timer_;
  int phase_ = 0;
  Mode mode_ = Mode::kFlicker;
  double blend_ = 0.5;
  double swipe_ = 0.5;
};

}  // namespace rivage
