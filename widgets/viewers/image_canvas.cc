#include "widgets/viewers/image_canvas.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace rivage {

int PairStepOfKey(int key) {
  if (key == Qt::Key_Right || key == Qt::Key_PageDown) return 1;
  if (key == Qt::Key_Left || key == Qt::Key_PageUp) return -1;
  return 0;
}

ImageCanvas::ImageCanvas(QWidget* parent) : QWidget(parent) {
  setMinimumSize(160, 110);
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
}

void ImageCanvas::setImage(const QImage& image, const QString& message) {
  pixmap_ = image.isNull() ? QPixmap() : QPixmap::fromImage(image);
  image_size_ = image.size();
  message_ = message;
  update();
}

void ImageCanvas::setMessage(const QString& message) {
  message_ = message;
  update();
}

void ImageCanvas::setView(const ViewState& view) {
  ViewState v = view;
  v.zoom = std::clamp(v.zoom, kMinZoom, kMaxZoom);
  if (v == view_) return;
  view_ = v;
  update();
}

void ImageCanvas::userSetView(const ViewState& view) {
  const ViewState before = view_;
  setView(view);
  if (view_ != before) emit viewChanged(view_);
}

double ImageCanvas::fitScale() const {
  if (image_size_.isEmpty()) return 1.0;
  return std::min(width() / static_cast<double>(image_size_.width()),
                  height() / static_cast<double>(image_size_.height()));
}

double ImageCanvas::scale() const { return fitScale() * view_.zoom; }

QPointF ImageCanvas::toImage(const QPointF& w) const {
  const double s = scale();
  const QPointF c(view_.center.x() * image_size_.width(), view_.center.y() * image_size_.height());
  return c + (w - QPointF(width() / 2.0, height() / 2.0)) / s;
}

QPointF ImageCanvas::toWidget(const QPointF& p) const {
  const double s = scale();
  const QPointF c(view_.center.x() * image_size_.width(), view_.center.y() * image_size_.height());
  return QPointF(width() / 2.0, height() / 2.0) + (p - c) * s;
}

QRectF ImageCanvas::imageRect() const {
  return QRectF(toWidget(QPointF(0, 0)),
                toWidget(QPointF(image_size_.width(), image_size_.height())));
}

void ImageCanvas::setMarker(std::optional<QPointF> image_point) {
  if (image_point == marker_) return;
  marker_ = image_point;
  update();
}

void ImageCanvas::zoomBy(double factor) {
  ViewState v = view_;
  v.zoom = std::clamp(v.zoom * factor, kMinZoom, kMaxZoom);
  userSetView(v);
}

void ImageCanvas::actualSize() {
  ViewState v = view_;
  v.zoom = 1.0 / fitScale();
  userSetView(v);
}

void ImageCanvas::fitToWindow() { userSetView(ViewState{}); }

void ImageCanvas::paintImage(QPainter& painter, const QRectF& target) {
  // Smooth when shrinking, sharp pixels when magnifying (to see what changed).
  painter.setRenderHint(QPainter::SmoothPixmapTransform, scale() < 1.0);
  painter.drawPixmap(target, pixmap_, QRectF(pixmap_.rect()));
}

void ImageCanvas::setShapes(std::vector<OverlayShape> shapes) {
  shapes_ = std::move(shapes);
  update();
}

void ImageCanvas::paintOverlay(QPainter& painter) {
  if (!image_size_.isEmpty()) {
    painter.setRenderHint(QPainter::Antialiasing);
    for (const OverlayShape& shape : shapes_) {
      QPolygonF on_widget;
      for (const QPointF& p : shape.polygon) on_widget << toWidget(p);
      if (on_widget.isEmpty()) continue;
      painter.setBrush(Qt::NoBrush);
      for (const auto& [color, width] :
           {std::pair{QColor(0, 0, 0, 180), 3.5}, {shape.color, 1.8}}) {
        painter.setPen(QPen(color, width, shape.dashed ? Qt::DashLine : Qt::SolidLine));
        if (shape.closed)
          painter.drawPolygon(on_widget);
        else
          painter.drawPolyline(on_widget);
      }
      if (!shape.text.isEmpty()) {
        painter.setPen(shape.color);
        painter.drawText(on_widget.first() + QPointF(3, -4), shape.text);
      }
    }
  }
  if (!marker_) return;
  const QPointF m = toWidget(*marker_);
  painter.setRenderHint(QPainter::Antialiasing);
  for (const auto& [color, width] :
       {std::pair{QColor(0, 0, 0, 200), 3.0}, {QColor(255, 230, 0), 1.2}}) {
    painter.setPen(QPen(color, width));
    painter.drawLine(QPointF(m.x() - 14, m.y()), QPointF(m.x() - 4, m.y()));
    painter.drawLine(QPointF(m.x() + 4, m.y()), QPointF(m.x() + 14, m.y()));
    painter.drawLine(QPointF(m.x(), m.y() - 14), QPointF(m.x(), m.y() - 4));
    painter.drawLine(QPointF(m.x(), m.y() + 4), QPointF(m.x(), m.y() + 14));
    painter.drawEllipse(m, 4.0, 4.0);
  }
}

void ImageCanvas::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), QColor(30, 30, 30));
  if (!image_size_.isEmpty()) paintImage(painter, imageRect());
  paintOverlay(painter);
  if (!message_.isEmpty()) {
    painter.setPen(QColor(235, 235, 235));
    painter.drawText(rect().adjusted(8, 6, -8, -6), Qt::AlignCenter | Qt::TextWordWrap, message_);
  }
}

void ImageCanvas::wheelEvent(QWheelEvent* event) {
  if (image_size_.isEmpty()) return;
  // Zoom about the point under the cursor: it stays where it is on screen.
  const QPointF pos = event->position();
  const QPointF anchor = toImage(pos);
  const double factor = std::pow(1.0015, event->angleDelta().y());
  ViewState v = view_;
  v.zoom = std::clamp(v.zoom * factor, kMinZoom, kMaxZoom);
  const double s = fitScale() * v.zoom;
  const QPointF c = anchor - (pos - QPointF(width() / 2.0, height() / 2.0)) / s;
  v.center = QPointF(c.x() / image_size_.width(), c.y() / image_size_.height());
  userSetView(v);
  event->accept();
}

void ImageCanvas::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QWidget::mousePressEvent(event);
  drag_from_ = event->position();
  dragged_ = false;
}

void ImageCanvas::mouseMoveEvent(QMouseEvent* event) {
  if (drag_from_ && !image_size_.isEmpty()) {
    const QPointF delta = (event->position() - *drag_from_) / scale();
    if (dragged_ || delta.manhattanLength() * scale() > 3) {
      dragged_ = true;
      drag_from_ = event->position();
      ViewState v = view_;
      v.center -= QPointF(delta.x() / image_size_.width(), delta.y() / image_size_.height());
      userSetView(v);
    }
  }
  emit hovered(toImage(event->position()));
}

void ImageCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && drag_from_ && !dragged_)
    emit clicked(toImage(event->position()));
  drag_from_.reset();
}

void ImageCanvas::leaveEvent(QEvent*) { emit left(); }

void ImageCanvas::keyPressEvent(QKeyEvent* event) {
  // Plus/minus/equal exist unshifted on AZERTY and QWERTY alike; digits do not.
  switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      zoomBy(1.25);
      break;
    case Qt::Key_Minus:
      zoomBy(0.8);
      break;
    case Qt::Key_F:
      fitToWindow();
      break;
    case Qt::Key_A:
      actualSize();
      break;
    default:
      QWidget::keyPressEvent(event);
  }
}

}  // namespace rivage
