#include "widgets/viewers/flicker_view.h"

#include <QKeyEvent>
#include <QPainter>
#include <algorithm>

namespace rivage {

FlickerView::FlickerView(QWidget* parent) : ImageCanvas(parent) {
  timer_.setInterval(kDefaultPeriodMs);
  connect(&timer_, &QTimer::timeout, this, &FlickerView::advance);
}

void FlickerView::setImages(const std::vector<QImage>& images, const QStringList& labels) {
  const bool same_count = images.size() == images_.size();
  images_ = images;
  labels_ = labels;
  pixmaps_.clear();
  for (const QImage& image : images_) pixmaps_.push_back(QPixmap::fromImage(image));
  setImageSize(images_.empty() ? QSize() : images_.front().size());
  if (!same_count) phase_ = 0;
  phase_ = std::clamp(phase_, 0, std::max(0, count() - 1));
  update();
}

const QImage& FlickerView::shownImage() const {
  static const QImage kNone;
  return images_.empty() ? kNone : images_[phase_];
}

void FlickerView::setPhase(int phase) {
  if (images_.empty()) return;
  phase = ((phase % count()) + count()) % count();
  if (phase == phase_) return;
  phase_ = phase;
  update();
  emit phaseChanged(phase_);
}

void FlickerView::advance() { setPhase(phase_ + 1); }

void FlickerView::flip() {
  setPlaying(false);
  advance();
}

void FlickerView::setPlaying(bool playing) {
  if (playing == timer_.isActive()) return;
  if (playing)
    timer_.start();
  else
    timer_.stop();
  emit playingChanged(playing);
}

void FlickerView::setPeriodMs(int ms) {
  timer_.setInterval(std::clamp(ms, kMinPeriodMs, kMaxPeriodMs));
}

void FlickerView::setMode(Mode mode) {
  mode_ = mode;
  update();
}

void FlickerView::setBlend(double alpha) {
  blend_ = std::clamp(alpha, 0.0, 1.0);
  update();
}

void FlickerView::setSwipe(double x) {
  swipe_ = std::clamp(x, 0.0, 1.0);
  update();
}

int FlickerView::otherIndex() const {
  // With more than two images (a time-lapse) the first is compared with the one shown.
  return count() < 2 ? 0 : std::max(1, phase_);
}

void FlickerView::paintImage(QPainter& painter, const QRectF& target) {
  if (pixmaps_.empty()) return;
  painter.setRenderHint(QPainter::SmoothPixmapTransform, scale() < 1.0);
  const auto draw = [&](const QPixmap& p) { painter.drawPixmap(target, p, QRectF(p.rect())); };
  const QPixmap& first = pixmaps_.front();
  const QPixmap& other = pixmaps_[otherIndex()];
  switch (mode_) {
    case Mode::kFlicker:
      draw(pixmaps_[phase_]);
      break;
    case Mode::kDifference:
      // |A - B| per channel: what did not change goes black.
      draw(first);
      painter.setCompositionMode(QPainter::CompositionMode_Difference);
      draw(other);
      painter.setCompositionMode(QPainter::CompositionMode_SourceOver);
      break;
    case Mode::kBlend:
      draw(first);
      painter.setOpacity(blend_);
      draw(other);
      painter.setOpacity(1.0);
      break;
    case Mode::kSwipe: {
      const double split = target.left() + swipe_ * target.width();
      painter.save();
      painter.setClipRect(
          QRectF(target.left(), target.top(), split - target.left(), target.height()));
      draw(first);
      painter.setClipRect(QRectF(split, target.top(), target.right() - split, target.height()));
      draw(other);
      painter.restore();
      painter.setPen(QPen(QColor(255, 230, 0), 1.5));
      painter.drawLine(QPointF(split, target.top()), QPointF(split, target.bottom()));
      break;
    }
  }
}

void FlickerView::paintOverlay(QPainter& painter) {
  ImageCanvas::paintOverlay(painter);
  if (images_.empty()) return;
  QString text;
  if (mode_ == Mode::kFlicker)
    text = labels_.value(phase_);
  else
    text = labels_.value(0) + QStringLiteral("  ·  ") + labels_.value(otherIndex());
  if (text.isEmpty()) return;
  const QRect box = painter.fontMetrics().boundingRect(text).adjusted(-6, -3, 6, 3);
  const QRect placed = box.translated(8 - box.left(), 8 - box.top());
  painter.fillRect(placed, QColor(0, 0, 0, 170));
  painter.setPen(QColor(255, 255, 255));
  painter.drawText(placed, Qt::AlignCenter, text);
}

void FlickerView::keyPressEvent(QKeyEvent* event) {
  const int step = PairStepOfKey(event->key());
  if (event->key() == Qt::Key_Space)
    flip();
  else if (event->key() == Qt::Key_P)
    togglePlaying();
  else if (step > 0)
    emit nextRequested();
  else if (step < 0)
    emit previousRequested();
  else
    ImageCanvas::keyPressEvent(event);
}

}  // namespace rivage
