#include "core/slam/triangulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace rivage {

double ReprojectionErrorPx(const CameraModel& camera, const Rigid3d& world_from_camera,
                           const Eigen::Vector3d& point_in_world, const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d point_in_camera = world_from_camera.Inverse() * point_in_world;
  Eigen::Vector2d projected;
  if (!camera.Project(point_in_camera, &projected)) return std::numeric_limits<double>::infinity();
  return (projected - pixel).norm();
}

LandmarkStatus CheckLandmark(const CameraModel& camera, const std::vector<Rigid3d>& world_from_cameras,
                             const std::vector<Eigen::Vector2d>& pixels, const SlamOptions& options,
                             double max_error_px, const Eigen::Vector3d& point) {
  if (static_cast<int>(pixels.size()) < options.min_track_length) return LandmarkStatus::kShortTrack;
  // Parallax: the widest angle between the rays to the point.
  double min_cos = 1.0;
  std::vector<Eigen::Vector3d> rays;
  rays.reserve(pixels.size());
  double error_sum = 0.0;
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Eigen::Vector3d in_camera = world_from_cameras[i].Inverse() * point;
    if (!(in_camera.z() >= options.min_depth_m && in_camera.norm() <= options.max_depth_m)) {
      return LandmarkStatus::kBehindCamera;
    }
    rays.push_back((point - world_from_cameras[i].translation).normalized());
    error_sum += ReprojectionErrorPx(camera, world_from_cameras[i], point, pixels[i]);
  }
  // The widest angle is between extreme rays; comparing each with the first and the last is
  // enough for a track along a path.
  for (const Eigen::Vector3d& ray : rays) {
    min_cos = std::min({min_cos, ray.dot(rays.front()), ray.dot(rays.back())});
  }
  const double parallax_deg = std::acos(std::clamp(min_cos, -1.0, 1.0)) * 180.0 / M_PI;
  if (parallax_deg < options.min_parallax_deg) return LandmarkStatus::kLowParallax;
  if (!(error_sum / pixels.size() <= max_error_px)) return LandmarkStatus::kLargeError;
  return LandmarkStatus::kValid;
}

LandmarkStatus TriangulateLandmark(const CameraModel& camera, const std::vector<Rigid3d>& world_from_cameras,
                                   const std::vector<Eigen::Vector2d>& pixels, const SlamOptions& options,
                                   double max_error_px, Eigen::Vector3d* point) {
  if (static_cast<int>(pixels.size()) < options.min_track_length) return LandmarkStatus::kShortTrack;
  // Minimises sum_i |(I - d_i d_i^T)(X - c_i)|^2 over X: the point nearest to every ray.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Eigen::Vector3d d = (world_from_cameras[i].rotation * camera.Unproject(pixels[i])).normalized();
    const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() - d * d.transpose();
    a += p;
    b += p * world_from_cameras[i].translation;
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(a);
  // Parallel rays make `a` singular along their direction.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(a);
  if (eigen.eigenvalues()(0) < 1e-9 * pixels.size()) return LandmarkStatus::kLowParallax;
  *point = ldlt.solve(b);
  return CheckLandmark(camera, world_from_cameras, pixels, options, max_error_px, *point);
}

}  // namespace rivage
