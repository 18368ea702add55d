#pragma once

#include <memory>
#include <vector>

#include "widgets/vtk/vtk_opengl_widget.h"

namespace rivage {

class SurveyModel;
class TimeCursor;

// The map: every survey's trajectory seen from above (north up), coloured per survey, and
// the current frame's camera position and viewing direction. Follows the TimeCursor: the
// cursor's ray is painted over VTK's image (paintOverlay), so moving it never re-renders the
// VTK scene (seconds of software OpenGL per minute of stepping through pairs).
class TrajectoryMapView : public VtkOpenGLWidget {
  Q_OBJECT

 public:
  TrajectoryMapView(SurveyModel* model, TimeCursor* cursor, QWidget* parent = nullptr);
  ~TrajectoryMapView() override;

  // Fits the camera to all trajectories.
  void resetView();
  // The map's local metric point (east, north) under a widget point, and back (top view).
  QPointF toWorld(QPointF widget_point);
  QPointF toWidget(double x, double y);
  // The current comparison: the reference and target trajectories drawn wide (others thin)
  // and a camera frustum (footprint wedge, 25 m) at each view-set frame of the reference.
  // Negative surveys clear it.
  void setComparison(int reference, int target, const std::vector<int>& reference_frames);
  int frustumCount() const;
  // Markers (a cross in a square, 3 m) at the places of the change annotations (local
  // metres, east and north).
  void setAnnotationPlaces(const std::vector<QPointF>& places);
  int annotationMarkerCount() const;
  // The frame drawn nearest to a widget point, within `max_px`; false when none.
  bool frameAt(QPointF widget_point, int* survey, int* frame, double max_px = 14.0);
  // The cursor's viewing ray (15 m from the camera, map coordinates), when there is one.
  bool cursorRay(QPointF* from, QPointF* to) const;

 protected:
  void resizeGL(int w, int h) override;
  void paintOverlay(QPainter& painter) override;
  void mousePressEvent(QMouseEvent* event) override;
  // A click (not a drag) on a trajectory moves the cursor to the nearest frame; hovering
  // names the survey and time.
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private slots:
  void rebuild();
  void updateCursor();
  void rebuildScene();
  void rebuildFrustums();

 private:
  struct Scene;
  // The scene changed: VTK renders it at the next paint.
  void renderScene();
  SurveyModel* model_;
  TimeCursor* cursor_;
  std::unique_ptr<Scene> scene_;
  int reference_ = -1;
  int target_ = -1;
  std::vector<int> viewset_frames_;
  std::vector<QPointF> annotation_places_;
  bool user_moved_ = false;  // keeps the user's zoom/pan across resizes
  QPointF press_at_;
  bool has_ray_ = false;
  QPointF ray_from_;
  QPointF ray_to_;
};

}  // namespace rivage
