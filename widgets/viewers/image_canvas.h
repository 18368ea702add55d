#pragma once

#include <QColor>
#include <QPixmap>
#include <QPointF>
#include <QPolygonF>
#include <QWidget>
#include <optional>
#include <vector>

namespace rivage {

// Zoom and pan of an image view, relative to the image so that views of images of different
// sizes (an original 704x480 frame beside its 320x240 registration) link sensibly: `zoom` is
// relative to fitting the image in the widget (1 = fit), `center` is the image point at the
// widget's centre as a fraction of the image size ((0.5, 0.5) = the image centre).
struct ViewState {
  double zoom = 1.0;
  QPointF center{0.5, 0.5};
  bool operator==(const ViewState& o) const { return zoom == o.zoom && center == o.center; }
  bool operator!=(const ViewState& o) const { return !(*this == o); }
};

// A shape drawn over the image (an annotation, a suggested change, one being drawn), in image
// pixel coordinates; `text` is written at its first point.
struct OverlayShape {
  QPolygonF polygon;
  QColor color = QColor(255, 200, 0);
  QString text;
  bool closed = true;   // false: a polyline (a polygon still being drawn)
  bool dashed = false;  // suggestions, not yet annotations
};

// The viewers' keys for the neighbouring pair: +1 for Right and PageDown, -1 for Left and
// PageUp, 0 for any other key.
int PairStepOfKey(int key);

// An image with zoom (wheel, about the cursor), pan (drag), 1:1 and fit, an optional
// crosshair marker, and a hook for overlays (annotations are drawn by subclasses or by
// whoever connects to overlayPainted). The base of the flicker and side-by-side viewers.
class ImageCanvas : public QWidget {
  Q_OBJECT

 public:
  static constexpr double kMinZoom = 0.25;
  static constexpr double kMaxZoom = 64.0;

  explicit ImageCanvas(QWidget* parent = nullptr);

  // GUI thread only (makes the QPixmap). A null image shows `message` instead.
  void setImage(const QImage& image, const QString& message = {});
  QSize imageSize() const { return image_size_; }
  const QString& message() const { return message_; }
  // Text drawn over the view (loading, missing image); empty for none.
  void setMessage(const QString& message);

  const ViewState& view() const { return view_; }
  // Sets the view without emitting viewChanged (used by ViewLink to follow another view).
  void setView(const ViewState& view);
  // Screen pixels per image pixel at the current zoom.
  double scale() const;
  QPointF toImage(const QPointF& widget_point) const;
  QPointF toWidget(const QPointF& image_point) const;

  // A crosshair at this image point (none when empty).
  void setMarker(std::optional<QPointF> image_point);
  const std::optional<QPointF>& marker() const { return marker_; }
  // Shapes drawn above the image (annotations and candidates of the pair shown).
  void setShapes(std::vector<OverlayShape> shapes);
  const std::vector<OverlayShape>& shapes() const { return shapes_; }

  QSize sizeHint() const override { return {480, 330}; }

 public slots:
  void zoomBy(double factor);
  void actualSize();  // 1:1, one image pixel per screen pixel
  void fitToWindow();

 signals:
  // The user changed zoom or pan (not emitted by setView).
  void viewChanged(const ViewState& view);
  // The mouse is over this image point (image pixel coordinates), or left the widget.
  void hovered(QPointF image_point);
  void left();
  void clicked(QPointF image_point);

 protected:
  // Draws the image into `target` (widget coordinates); the flicker viewer overrides it.
  virtual void paintImage(QPainter& painter, const QRectF& target);
  // Drawn above the image, in widget coordinates; default: the shapes and the marker crosshair.
  virtual void paintOverlay(QPainter& painter);
  const QPixmap& pixmap() const { return pixmap_; }
  // The image's rectangle on the widget at the current view.
  QRectF imageRect() const;
  // For subclasses drawing several images of one size.
  void setImageSize(QSize size) { image_size_ = size; }

  void paintEvent(QPaintEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  double fitScale() const;
  void userSetView(const ViewState& view);

  QPixmap pixmap_;
  QSize image_size_;
  QString message_;
  ViewState view_;
  std::optional<QPointF> marker_;
  std::vector<OverlayShape> shapes_;
  std::optional<QPointF> drag_from_;
  bool dragged_ = false;
};

}  // namespace rivage
