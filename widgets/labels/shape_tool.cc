#include "widgets/labels/shape_tool.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <algorithm>

namespace rivage {

ShapeTool::ShapeTool(ImageCanvas* canvas, QObject* parent) : QObject(parent), canvas_(canvas) {
  canvas_->installEventFilter(this);
}

void ShapeTool::setKind(Kind kind) {
  outline_.clear();
  dragging_ = false;
  if (kind_ != kind) {
    kind_ = kind;
    canvas_->setCursor(kind == Kind::kNone ? Qt::ArrowCursor : Qt::CrossCursor);
    emit kindChanged(kind);
  }
  Show();
}

void ShapeTool::setShapes(std::vector<OverlayShape> shapes) {
  shapes_ = std::move(shapes);
  Show();
}

void ShapeTool::Show() {
  std::vector<OverlayShape> all = shapes_;
  if (!outline_.isEmpty()) {
    OverlayShape drawing;
    drawing.polygon = outline_;
    drawing.color = QColor(0, 220, 255);
    drawing.closed = kind_ == Kind::kRectangle;
    all.push_back(drawing);
  }
  canvas_->setShapes(std::move(all));
}

QPointF ShapeTool::Clamped(const QPointF& widget_point) const {
  const QPointF p = canvas_->toImage(widget_point);
  const QSize size = canvas_->imageSize();
  return {std::clamp(p.x(), 0.0, static_cast<double>(size.width())),
          std::clamp(p.y(), 0.0, static_cast<double>(size.height()))};
}

void ShapeTool::Finish() {
  QPolygonF polygon = outline_;
  if (kind_ == Kind::kRectangle && polygon.size() == 2) {
    const QRectF r = QRectF(polygon[0], polygon[1]).normalized();
    polygon = QPolygonF({r.topLeft(), r.topRight(), r.bottomRight(), r.bottomLeft()});
    // A click without a drag is not a rectangle: keep drawing.
    if (r.width() < 2 || r.height() < 2) {
      outline_.clear();
      Show();
      return;
    }
  }
  if (polygon.size() < 3) return;  // a polygon needs three corners
  setKind(Kind::kNone);
  emit drawn(polygon);
}

bool ShapeTool::eventFilter(QObject* watched, QEvent* event) {
  if (watched != canvas_ || kind_ == Kind::kNone || canvas_->imageSize().isEmpty())
    return QObject::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() != Qt::LeftButton) return false;
      if (kind_ == Kind::kRectangle) {
        outline_ = QPolygonF({Clamped(e->position()), Clamped(e->position())});
        dragging_ = true;
      } else {
        outline_ << Clamped(e->position());
      }
      Show();
      return true;
    }
    case QEvent::MouseMove: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (kind_ == Kind::kRectangle && dragging_) {
        outline_[1] = Clamped(e->position());
        Show();
        return true;
      }
      return false;  // hover readouts keep working
    }
    case QEvent::MouseButtonRelease: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() != Qt::LeftButton) return false;
      if (kind_ == Kind::kRectangle && dragging_) {
        dragging_ = false;
        outline_[1] = Clamped(e->position());
        Finish();
      }
      return true;
    }
    case QEvent::MouseButtonDblClick:
      if (kind_ == Kind::kPolygon) Finish();
      return true;
    case QEvent::KeyPress: {
      auto* e = static_cast<QKeyEvent*>(event);
      if (e->key() == Qt::Key_Escape) {
        setKind(Kind::kNone);
        return true;
      }
      if (kind_ == Kind::kPolygon && (e->key() == Qt::Key_Return || e->key() == Qt::Key_Enter)) {
        Finish();
        return true;
      }
      return false;
    }
    default:
      return false;
  }
}

}  // namespace rivage
