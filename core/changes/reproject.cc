#include "core/changes/reproject.h"

#include <algorithm>

#include "core/util/error.h"

namespace rivage::changes {

void ReprojectOptions::Check() const {
  RIVAGE_CHECK(max_depth_m > 0, "ReprojectOptions.max_depth_m must be positive");
  RIVAGE_CHECK(near_m > 0 && near_m < max_depth_m,
               "ReprojectOptions.near_m must be positive and below max_depth_m");
}

std::vector<Eigen::Vector2d> ReprojectPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                              const Rigid3d& source_world_from_camera,
                                              const CameraModel& source_camera,
                                              const Eigen::Vector3d& place,
                                              const Rigid3d& target_world_from_camera,
                                              const CameraModel& target_camera,
                                              const ReprojectOptions& options) {
  options.Check();
  if (polygon.size() < 3 || !place.allFinite()) return {};
  const Rigid3d target_from_world = target_world_from_camera.Inverse();
  const Eigen::Vector3d place_in_target = target_from_world * place;
  if (place_in_target.z() < options.near_m || place_in_target.norm() > options.max_depth_m)
    return {};
  // The vertices on the plane through the place facing the source camera (unit-z rays).
  const double depth = (source_world_from_camera.Inverse() * place).z();
  if (depth <= 0) return {};
  std::vector<Eigen::Vector3d> in_target;
  for (const Eigen::Vector2d& v : polygon) {
    const Eigen::Vector3d in_source = source_camera.Unproject(v) * depth;
    in_target.push_back(target_from_world * (source_world_from_camera * in_source));
  }
  in_target =
      ClipPolygon(in_target, [&](const Eigen::Vector3d& p) { return p.z() - options.near_m; });
  // Then in the normalised image plane, to a frame a little larger than the image's (the lens
  // polynomial folds back far outside it), and in pixels to the image.
  double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
  const double w = target_camera.width - 0.5, h = target_camera.height - 0.5;
  for (const Eigen::Vector2d& border :
       {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(w, -0.5), Eigen::Vector2d(w, h),
        Eigen::Vector2d(-0.5, h), Eigen::Vector2d(w / 2, -0.5), Eigen::Vector2d(w / 2, h),
        Eigen::Vector2d(-0.5, h / 2), Eigen::Vector2d(w, h / 2)}) {
    const Eigen::Vector3d ray = target_camera.Unproject(border);
    lo_x = std::min(lo_x, ray.x()), hi_x = std::max(hi_x, ray.x());
    lo_y = std::min(lo_y, ray.y()), hi_y = std::max(hi_y, ray.y());
  }
  const double margin = 0.05 * std::max(hi_x - lo_x, hi_y - lo_y);
  std::vector<Eigen::Vector2d> normalised;
  for (const Eigen::Vector3d& p : in_target) normalised.emplace_back(p.x() / p.z(), p.y() / p.z());
  using V = Eigen::Vector2d;
  normalised = ClipPolygon(normalised, [&](const V& p) { return p.x() - (lo_x - margin); });
  normalised = ClipPolygon(normalised, [&](const V& p) { return (hi_x + margin) - p.x(); });
  normalised = ClipPolygon(normalised, [&](const V& p) { return p.y() - (lo_y - margin); });
  normalised = ClipPolygon(normalised, [&](const V& p) { return (hi_y + margin) - p.y(); });
  std::vector<Eigen::Vector2d> pixels;
  for (const Eigen::Vector2d& n : normalised) {
    Eigen::Vector2d pixel;
    if (target_camera.Project(Eigen::Vector3d(n.x(), n.y(), 1.0), &pixel)) pixels.push_back(pixel);
  }
  pixels = ClipPolygon(pixels, [&](const V& p) { return p.x() + 0.5; });
  pixels = ClipPolygon(pixels, [&](const V& p) { return w - p.x(); });
  pixels = ClipPolygon(pixels, [&](const V& p) { return p.y() + 0.5; });
  pixels = ClipPolygon(pixels, [&](const V& p) { return h - p.y(); });
  if (pixels.size() < 3) return {};
  return pixels;
}

}  // namespace rivage::changes
