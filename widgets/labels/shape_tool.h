#pragma once

#include <QObject>
#include <QPolygonF>
#include <vector>

#include "widgets/viewers/image_canvas.h"

namespace rivage {

// Drawing an annotation's outline on a viewer: a rectangle (drag) or a polygon (a click per
// corner; double-click, Enter or Return closes it, Escape drops it). Works as an event filter
// on the canvas, so the viewer keeps its own zoom, pan and keys while no tool is chosen. The
// canvas shows `setShapes()` and the outline being drawn.
class ShapeTool : public QObject {
  Q_OBJECT

 public:
  enum class Kind { kNone, kRectangle, kPolygon };
  explicit ShapeTool(ImageCanvas* canvas, QObject* parent = nullptr);

  ImageCanvas* canvas() const { return canvas_; }
  Kind kind() const { return kind_; }
  void setKind(Kind kind);  // drops an outline being drawn
  // What the canvas shows besides the outline being drawn.
  void setShapes(std::vector<OverlayShape> shapes);

 signals:
  // A finished outline, image pixels clamped to the image; the tool is back to kNone.
  void drawn(const QPolygonF& polygon);
  void kindChanged(Kind kind);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QPointF Clamped(const QPointF& widget_point) const;
  void Finish();
  void Show();

  ImageCanvas* canvas_;
  Kind kind_ = Kind::kNone;
  std::vector<OverlayShape> shapes_;
  QPolygonF outline_;
  bool dragging_ = false;
};

}  // namespace rivage
