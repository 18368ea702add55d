#include "core/slam/triangulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace rivage::slam {

double ReprojectionErrorPx(const CameraModel& camera, const Rigid3d& world_from_camera,
                           const Eigen::Vector3d& point_in_world, const Eigen::Vector2d& pixel) {
  const Eigen::Vector3d point_in_camera = world_from_camera.Inverse() * point_in_world;
  Eigen::Vector2d projected;
  if (!camera.Project(point_in_camera, &projected)) return std::numeric_limits<double>::infinity();
  return (projected - pixel).norm();
}

namespace {

// A few damped Gauss-Newton steps on the reprojection error from the midpoint estimate. The
// point nearest all rays weighs each ray by its length: a far observation's angular error
// counts more than a near one's. The pixels are what was measured, so the best-fitting point
// minimises their error (as GTSAM's smart factors triangulate).
void RefineByReprojection(const CameraModel& camera, const std::vector<Rigid3d>& world_from_cameras,
                          const std::vector<Eigen::Vector2d>& pixels, int iterations,
                          Eigen::Vector3d* point) {
  const int n = static_cast<int>(pixels.size());
  std::vector<Rigid3d> camera_from_world(n);
  for (int i = 0; i < n; ++i) camera_from_world[i] = world_from_cameras[i].Inverse();
  auto residuals = [&](const Eigen::Vector3d& x, Eigen::VectorXd* r) {
    r->resize(2 * n);
    for (int i = 0; i < n; ++i) {
      Eigen::Vector2d projected;
      if (!camera.Project(camera_from_world[i] * x, &projected)) return false;
      r->segment<2>(2 * i) = projected - pixels[i];
    }
    return true;
  };
  Eigen::VectorXd r, r_plus, r_minus;
  if (!residuals(*point, &r)) return;
  double cost = r.squaredNorm(), lambda = 1e-3;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    Eigen::MatrixXd jacobian(2 * n, 3);
    const double h = 1e-6 * std::max(1.0, point->norm());
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d plus = *point, minus = *point;
      plus[k] += h;
      minus[k] -= h;
      if (!residuals(plus, &r_plus) || !residuals(minus, &r_minus)) return;
      jacobian.col(k) = (r_plus - r_minus) / (2 * h);
    }
    const Eigen::Matrix3d jtj = jacobian.transpose() * jacobian;
    const Eigen::Vector3d jtr = jacobian.transpose() * r;
    bool improved = false;
    while (lambda < 1e6) {
      Eigen::Matrix3d damped = jtj;
      damped.diagonal() *= 1.0 + lambda;
      const Eigen::Vector3d candidate = *point - damped.ldlt().solve(jtr);
      Eigen::VectorXd r_candidate;
      if (residuals(candidate, &r_candidate) && r_candidate.squaredNorm() < cost) {
        const double gain = cost - r_candidate.squaredNorm();
        *point = candidate;
        r = r_candidate;
        cost = r.squaredNorm();
        lambda = std::max(1e-6, lambda / 10);
        improved = gain > 1e-6 * cost;
        break;
      }
      lambda *= 10;
    }
    if (!improved) return;
  }
}

}  // namespace

LandmarkStatus CheckLandmark(const CameraModel& camera,
                             const std::vector<Rigid3d>& world_from_cameras,
                             const std::vector<Eigen::Vector2d>& pixels, const SlamOptions& options,
                             double max_error_px, const Eigen::Vector3d& point) {
  if (static_cast<int>(pixels.size()) < options.min_track_length)
    return LandmarkStatus::kShortTrack;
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

LandmarkStatus TriangulateLandmark(const CameraModel& camera,
                                   const std::vector<Rigid3d>& world_from_cameras,
                                   const std::vector<Eigen::Vector2d>& pixels,
                                   const SlamOptions& options, double max_error_px,
                                   Eigen::Vector3d* point) {
  if (static_cast<int>(pixels.size()) < options.min_track_length)
    return LandmarkStatus::kShortTrack;
  // Minimises sum_i |(I - d_i d_i^T)(X - c_i)|^2 over X: the point nearest to every ray.
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Eigen::Vector3d d =
        (world_from_cameras[i].rotation * camera.Unproject(pixels[i])).normalized();
    const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() - d * d.transpose();
    a += p;
    b += p * world_from_cameras[i].translation;
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(a);
  // Parallel rays make `a` singular along their direction.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(a);
  if (eigen.eigenvalues()(0) < 1e-9 * pixels.size()) return LandmarkStatus::kLowParallax;
  *point = ldlt.solve(b);
  RefineByReprojection(camera, world_from_cameras, pixels, options.triangulation_iterations, point);
  return CheckLandmark(camera, world_from_cameras, pixels, options, max_error_px, *point);
}

}  // namespace rivage::slam
