#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/geometry/camera_model.h"
#include "core/geometry/rigid3.h"

namespace rivage::changes {

// An annotation's outline as another frame sees it (another survey's frame of the same place).
// Each vertex's ray from the source camera is cut by the plane through the annotation's 3D
// place (its shore point, PlaceOfPixel) that faces the source camera, so the outline keeps its
// size on the shore; the polygon of those points is clipped in 3D to the target camera's near
// side, projected (with its lens distortion) and clipped to the target image. Empty when the
// place is behind the target camera or further than max_depth_m from it (the shore beyond is
// hidden by what is nearer), or when nothing of the polygon falls in the image.
struct ReprojectOptions {
  double max_depth_m = 60.0;  // the place further from the target camera: not shown
  double near_m = 0.5;        // the target's near plane
  void Check() const;
};

std::vector<Eigen::Vector2d> ReprojectPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                              const Rigid3d& source_world_from_camera,
                                              const CameraModel& source_camera,
                                              const Eigen::Vector3d& place,
                                              const Rigid3d& target_world_from_camera,
                                              const CameraModel& target_camera,
                                              const ReprojectOptions& options = {});

// Sutherland–Hodgman: the part of a polygon inside the half-plane inside(p) >= 0 (inside is
// affine, e.g. x - x0), vertices in order.
template <typename Point, typename Inside>
std::vector<Point> ClipPolygon(const std::vector<Point>& polygon, Inside inside) {
  std::vector<Point> out;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Point& a = polygon[i];
    const Point& b = polygon[(i + 1) % polygon.size()];
    const double da = inside(a), db = inside(b);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

}  // namespace rivage::changes
