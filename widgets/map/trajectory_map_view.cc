#include "widgets/map/trajectory_map_view.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyLine.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <vector>

#include "widgets/common/survey_model.h"
#include "widgets/common/survey_palette.h"
#include "widgets/common/time_cursor.h"

namespace rivage {
namespace {

const unsigned char kShoreColour[3] = {110, 210, 90};
const unsigned char kWaterColour[3] = {70, 130, 230};
const unsigned char kSkyColour[3] = {170, 170, 170};

// Landmarks as points, coloured by class (shore green, water blue, sky grey).
vtkSmartPointer<vtkActor> LandmarkActor(const slam::SlamMap& slam) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetName("class");
  for (const slam::SlamLandmarkRow& l : slam.landmarks) {
    const vtkIdType id = pts->InsertNextPoint(l.point.x(), l.point.y(), 0.05);
    verts->InsertNextCell(1, &id);
    const unsigned char* c = l.cls == LandmarkClass::kShore   ? kShoreColour
                             : l.cls == LandmarkClass::kWater ? kWaterColour
                                                              : kSkyColour;
    colours->InsertNextTypedTuple(c);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetVerts(verts);
  poly->GetPointData()->SetScalars(colours);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(2.0f);
  actor->GetProperty()->LightingOff();
  return actor;
}

vtkSmartPointer<vtkActor> PolylineActor(const std::vector<Eigen::Vector3d>& points,
                                        const QColor& color, float width) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  // Breaks the line where consecutive points jump (e.g. a survey restarted elsewhere).
  std::vector<vtkIdType> run;
  auto flush = [&] {
    if (run.size() >= 2) lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
    run.clear();
  };
  for (size_t i = 0; i < points.size(); ++i) {
    if (i > 0 && (points[i] - points[i - 1]).norm() > 25.0) flush();
    run.push_back(pts->InsertNextPoint(points[i].x(), points[i].y(), points[i].z()));
  }
  flush();
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetLines(lines);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(color.redF(), color.greenF(), color.blueF());
  actor->GetProperty()->SetLineWidth(width);
  // Core-profile GL ignores glLineWidth > 1; tube imposters honour the width.
  actor->GetProperty()->SetRenderLinesAsTubes(width > 1.0f);
  actor->GetProperty()->LightingOff();
  return actor;
}

}  // namespace

struct TrajectoryMapView::Scene {
  std::vector<vtkSmartPointer<vtkActor>> trajectories;
  vtkSmartPointer<vtkActor> frustums;
  int frustum_count = 0;
  vtkSmartPointer<vtkActor> annotations;
  int annotation_count = 0;
  vtkNew<vtkTextActor> legend;
};

TrajectoryMapView::TrajectoryMapView(SurveyModel* model, TimeCursor* cursor, QWidget* parent)
    : VtkOpenGLWidget(parent), model_(model), cursor_(cursor), scene_(std::make_unique<Scene>()) {
  renderer()->SetBackground(0.08, 0.11, 0.16);
  scene_->legend->GetTextProperty()->SetFontSize(14);
  scene_->legend->GetTextProperty()->SetColor(0.9, 0.9, 0.9);
  scene_->legend->SetPosition(10, 10);
  renderer()->AddActor2D(scene_->legend);
  connect(model_, &SurveyModel::surveysChanged, this, &TrajectoryMapView::rebuild);
  connect(cursor_, &TimeCursor::changed, this, &TrajectoryMapView::updateCursor);
  rebuild();
}

TrajectoryMapView::~TrajectoryMapView() = default;

void TrajectoryMapView::rebuild() {
  rebuildScene();
  resetView();
  updateCursor();
}

void TrajectoryMapView::renderScene() { update(); }

void TrajectoryMapView::rebuildScene() {
  for (auto& actor : scene_->trajectories) renderer()->RemoveActor(actor);
  scene_->trajectories.clear();
  QString legend;
  for (int s = 0; s < model_->count(); ++s) {
    const Survey& survey = model_->survey(s);
    // At most ~2,000 points a line: 33 surveys of 4,000 frames stay quick to draw in software
    // OpenGL, and a frame every ~2 m is finer than the map shows.
    const size_t stride = std::max<size_t>(1, survey.frames.size() / 2000);
    std::vector<Eigen::Vector3d> points;
    points.reserve(survey.frames.size() / stride + 1);
    for (size_t i = 0; i < survey.frames.size(); i += stride)
      points.emplace_back(survey.frames[i].x, survey.frames[i].y, 0.0);
    if (!survey.frames.empty() && (survey.frames.size() - 1) % stride != 0)
      points.emplace_back(survey.frames.back().x, survey.frames.back().y, 0.0);
    const slam::SlamMap* slam = model_->slam(s);
    // With SLAM results the raw GPS track is dimmed under the optimised trajectory; with a
    // comparison shown, its two surveys stand out.
    const bool compared = s == reference_ || s == target_;
    // Wide lines are drawn as tubes, costly in software OpenGL: many surveys get thin ones.
    const float width = reference_ >= 0       ? (compared ? 4.0f : 1.0f)
                        : model_->count() > 8 ? 1.0f
                                              : 3.0f;
    auto actor = PolylineActor(points, slam ? SurveyColor(s).darker(220) : SurveyColor(s),
                               slam ? 1.0f : width);
    renderer()->AddActor(actor);
    scene_->trajectories.push_back(actor);
    if (slam != nullptr) {
      std::vector<Eigen::Vector3d> optimised;
      for (const slam::SlamPoseRow& pose : slam->poses)
        optimised.emplace_back(pose.position.x(), pose.position.y(), 0.02);
      auto line = PolylineActor(optimised, SurveyColor(s), 3.0f);
      renderer()->AddActor(line);
      scene_->trajectories.push_back(line);
      auto landmarks = LandmarkActor(*slam);
      renderer()->AddActor(landmarks);
      scene_->trajectories.push_back(landmarks);
    }
    legend += tr("%1 — %n frame(s)", nullptr, static_cast<int>(survey.frames.size()))
                  .arg(QString::fromStdString(survey.id));
    legend += QLatin1Char('\n');
  }
  scene_->legend->SetInput(legend.trimmed().toUtf8().constData());
  rebuildFrustums();
}

void TrajectoryMapView::setComparison(int reference, int target, const std::vector<int>& frames) {
  if (reference == reference_ && target == target_ && frames == viewset_frames_) return;
  reference_ = reference;
  target_ = target;
  viewset_frames_ = frames;
  rebuildScene();  // keeps the user's view
  renderScene();
}

int TrajectoryMapView::frustumCount() const { return scene_->frustum_count; }

void TrajectoryMapView::setAnnotationPlaces(const std::vector<QPointF>& places) {
  // Called when a comparison opens or an annotation is made: no render when nothing moved.
  if (places == annotation_places_) return;
  if (scene_->annotations) renderer()->RemoveActor(scene_->annotations);
  scene_->annotations = nullptr;
  scene_->annotation_count = 0;
  annotation_places_ = places;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  constexpr double kHalf = 1.5;  // metres
  for (const QPointF& p : places) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    const double corners[4][2] = {
        {-kHalf, -kHalf}, {kHalf, -kHalf}, {kHalf, kHalf}, {-kHalf, kHalf}};
    vtkIdType ids[4];
    for (int i = 0; i < 4; ++i)
      ids[i] = pts->InsertNextPoint(p.x() + corners[i][0], p.y() + corners[i][1], 0.3);
    const vtkIdType square[5] = {ids[0], ids[1], ids[2], ids[3], ids[0]};
    lines->InsertNextCell(5, square);
    const vtkIdType cross1[2] = {ids[0], ids[2]}, cross2[2] = {ids[1], ids[3]};
    lines->InsertNextCell(2, cross1);
    lines->InsertNextCell(2, cross2);
    ++scene_->annotation_count;
  }
  if (scene_->annotation_count > 0) {
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    poly->SetLines(lines);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    scene_->annotations = vtkSmartPointer<vtkActor>::New();
    scene_->annotations->SetMapper(mapper);
    scene_->annotations->GetProperty()->SetColor(1.0, 0.25, 0.35);
    scene_->annotations->GetProperty()->SetLineWidth(2.0f);
    scene_->annotations->GetProperty()->LightingOff();
    renderer()->AddActor(scene_->annotations);
  }
  update();
}

int TrajectoryMapView::annotationMarkerCount() const { return scene_->annotation_count; }

void TrajectoryMapView::rebuildFrustums() {
  if (scene_->frustums) renderer()->RemoveActor(scene_->frustums);
  scene_->frustums = nullptr;
  scene_->frustum_count = 0;
  if (reference_ < 0 || reference_ >= model_->count()) return;
  const Survey& survey = model_->survey(reference_);
  // The horizontal field of view from the camera model: half-angle atan(w / 2 fx).
  const double half = std::atan2(0.5 * survey.camera.width, survey.camera.fx);
  constexpr double kRange = 25.0;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  for (int f : viewset_frames_) {
    if (f < 0 || f >= static_cast<int>(survey.frames.size())) continue;
    const Frame& frame = survey.frames[f];
    Eigen::Vector3d dir = survey.ViewDirection(frame);
    dir.z() = 0;
    if (dir.norm() < 1e-6) continue;
    dir.normalize();
    const Eigen::Vector3d side(-dir.y(), dir.x(), 0);
    const Eigen::Vector3d o(frame.x, frame.y, 0.15);
    const Eigen::Vector3d l = o + kRange * (std::cos(half) * dir + std::sin(half) * side);
    const Eigen::Vector3d r = o + kRange * (std::cos(half) * dir - std::sin(half) * side);
    const vtkIdType ids[4] = {pts->InsertNextPoint(o.data()), pts->InsertNextPoint(l.data()),
                              pts->InsertNextPoint(r.data()), 0};
    const vtkIdType wedge[4] = {ids[0], ids[1], ids[2], ids[0]};
    lines->InsertNextCell(4, wedge);
    ++scene_->frustum_count;
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetLines(lines);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  scene_->frustums = vtkSmartPointer<vtkActor>::New();
  scene_->frustums->SetMapper(mapper);
  scene_->frustums->GetProperty()->SetColor(1.0, 0.85, 0.2);
  scene_->frustums->GetProperty()->SetOpacity(0.8);
  scene_->frustums->GetProperty()->LightingOff();
  renderer()->AddActor(scene_->frustums);
}

void TrajectoryMapView::resetView() {
  // Top-down, north up, fitted to the trajectories' bounding box (ResetCamera fits a
  // bounding sphere, which wastes most of a wide view on a long track).
  double bounds[6] = {-50, 50, -50, 50, 0, 0};
  bool any = false;
  for (int s = 0; s < model_->count(); ++s)
    for (const Frame& f : model_->survey(s).frames) {
      if (!any) {
        bounds[0] = bounds[1] = f.x;
        bounds[2] = bounds[3] = f.y;
        any = true;
      }
      bounds[0] = std::min(bounds[0], f.x);
      bounds[1] = std::max(bounds[1], f.x);
      bounds[2] = std::min(bounds[2], f.y);
      bounds[3] = std::max(bounds[3], f.y);
    }
  const double cx = 0.5 * (bounds[0] + bounds[1]), cy = 0.5 * (bounds[2] + bounds[3]);
  const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.0;
  const double half =
      std::max({0.5 * (bounds[3] - bounds[2]), 0.5 * (bounds[1] - bounds[0]) / aspect, 5.0});
  vtkCamera* camera = renderer()->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(cx, cy, 0);
  camera->SetPosition(cx, cy, 1000);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(half * 1.1);
  renderer()->ResetCameraClippingRange();
  user_moved_ = false;
  renderScene();
}

void TrajectoryMapView::mousePressEvent(QMouseEvent* event) {
  user_moved_ = true;
  press_at_ = event->position();
  VtkOpenGLWidget::mousePressEvent(event);
}

void TrajectoryMapView::mouseReleaseEvent(QMouseEvent* event) {
  VtkOpenGLWidget::mouseReleaseEvent(event);
  if (event->button() != Qt::LeftButton || (event->position() - press_at_).manhattanLength() > 4)
    return;
  int s = -1, f = -1;
  if (frameAt(event->position(), &s, &f)) cursor_->setCurrent(s, f);
}

void TrajectoryMapView::mouseMoveEvent(QMouseEvent* event) {
  VtkOpenGLWidget::mouseMoveEvent(event);
  int s = -1, f = -1;
  if (event->buttons() == Qt::NoButton && frameAt(event->position(), &s, &f)) {
    const Survey& survey = model_->survey(s);
    const Frame& frame = survey.frames[f];
    setToolTip(tr("Survey %1 · image %2 · t+%3 s")
                   .arg(QString::fromStdString(survey.id))
                   .arg(frame.seq)
                   .arg(frame.t - survey.frames.front().t, 0, 'f', 1));
  } else {
    setToolTip(QString());
  }
}

QPointF TrajectoryMapView::toWorld(QPointF p) {
  // The camera looks straight down (resetView): a parallel projection whose height spans
  // twice the parallel scale.
  vtkCamera* camera = renderer()->GetActiveCamera();
  double focal[3];
  camera->GetFocalPoint(focal);
  const double per_px = 2.0 * camera->GetParallelScale() / std::max(1, height());
  return {focal[0] + (p.x() - width() / 2.0) * per_px,
          focal[1] - (p.y() - height() / 2.0) * per_px};
}

QPointF TrajectoryMapView::toWidget(double x, double y) {
  vtkCamera* camera = renderer()->GetActiveCamera();
  double focal[3];
  camera->GetFocalPoint(focal);
  const double per_px = 2.0 * camera->GetParallelScale() / std::max(1, height());
  return {width() / 2.0 + (x - focal[0]) / per_px, height() / 2.0 - (y - focal[1]) / per_px};
}

bool TrajectoryMapView::frameAt(QPointF p, int* survey, int* frame, double max_px) {
  const QPointF w = toWorld(p);
  const double per_px =
      2.0 * renderer()->GetActiveCamera()->GetParallelScale() / std::max(1, height());
  double best = max_px * per_px * max_px * per_px;
  bool found = false;
  for (int s = 0; s < model_->count(); ++s) {
    const std::vector<Frame>& frames = model_->survey(s).frames;
    for (int f = 0; f < static_cast<int>(frames.size()); ++f) {
      const double dx = frames[f].x - w.x(), dy = frames[f].y - w.y();
      const double d = dx * dx + dy * dy;
      // The current survey wins ties, so a click on overlapping tracks stays on it.
      if (d < best || (d == best && s == cursor_->survey())) {
        best = d;
        *survey = s;
        *frame = f;
        found = true;
      }
    }
  }
  return found;
}

void TrajectoryMapView::wheelEvent(QWheelEvent* event) {
  user_moved_ = true;
  VtkOpenGLWidget::wheelEvent(event);
}

void TrajectoryMapView::resizeGL(int w, int h) {
  VtkOpenGLWidget::resizeGL(w, h);
  if (!user_moved_) resetView();
}

void TrajectoryMapView::paintOverlay(QPainter& painter) {
  QPointF from, to;
  if (!cursorRay(&from, &to)) return;
  painter.setRenderHint(QPainter::Antialiasing);
  const QPointF a = toWidget(from.x(), from.y()), b = toWidget(to.x(), to.y());
  painter.setPen(QPen(QColor(0, 0, 0, 160), 4.0, Qt::SolidLine, Qt::RoundCap));
  painter.drawLine(a, b);
  painter.setPen(QPen(QColor(255, 255, 255), 2.0, Qt::SolidLine, Qt::RoundCap));
  painter.drawLine(a, b);
  painter.setBrush(QColor(255, 255, 255));
  painter.drawEllipse(a, 3.0, 3.0);
}

bool TrajectoryMapView::cursorRay(QPointF* from, QPointF* to) const {
  if (!has_ray_) return false;
  *from = ray_from_;
  *to = ray_to_;
  return true;
}

void TrajectoryMapView::updateCursor() {
  has_ray_ = false;
  const int s = cursor_->survey(), f = cursor_->frame();
  if (s >= 0 && s < model_->count() && f >= 0 &&
      f < static_cast<int>(model_->survey(s).frames.size())) {
    const Survey& survey = model_->survey(s);
    const Frame& frame = survey.frames[f];
    Eigen::Vector3d dir = survey.ViewDirection(frame);
    dir.z() = 0;
    if (dir.norm() > 1e-6) dir.normalize();
    // The viewing direction as a 15 m ray from the camera.
    has_ray_ = true;
    ray_from_ = QPointF(frame.x, frame.y);
    ray_to_ = QPointF(frame.x + 15.0 * dir.x(), frame.y + 15.0 * dir.y());
  }
  update();  // a repaint over the image: VTK's scene is unchanged
}

}  // namespace rivage
