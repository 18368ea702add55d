#pragma once

// m_t^j: reprojection of landmark l_j into the camera of x_t. Include only from .cc files
// (Ceres).

#include <ceres/ceres.h>
#include <Eigen/Core>

#include "core/geometry/camera_model.h"
#include "core/slam/cost_functions/rotation.h"

namespace rivage::slam::cost {

// The camera sits at the boat's origin, turned by the known pan/tilt (C = camera_from_boat):
//   X = C R^T (l - p)                                  (landmark in the camera frame)
//   (x, y) = (X1 / X3, X2 / X3),  r2 = x^2 + y^2
//   radial = 1 + k1 r2 + k2 r2^2 + k3 r2^3
//   x_d = x radial + 2 p1 x y + p2 (r2 + 2 x^2),  y_d = y radial + p1 (r2 + 2 y^2) + 2 p2 x y
//   pi(l) = (fx x_d + cx, fy y_d + cy)
//   r = (pi(l) - z) / sigma_px                         (z: the tracked pixel)
// A robust loss is set where the residual is added (KLT slips on occluding branches).
struct ReprojectionCost {
  ReprojectionCost(const CameraModel& camera, const Eigen::Matrix3d& camera_from_boat,
                   const Eigen::Vector2d& pixel, double sigma)
      : camera_(camera), pixel_(pixel), inv_sigma_(1.0 / sigma) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) c_[3 * i + j] = camera_from_boat(i, j);
  }

  template <typename T>
  bool operator()(const T* pose, const T* point, T* residual) const {
    T r[9];
    EulerToRotation(pose + 3, r);
    const T d[3] = {point[0] - pose[0], point[1] - pose[1], point[2] - pose[2]};
    T in_boat[3], in_camera[3];
    MatTransposeVec(r, d, in_boat);
    for (int i = 0; i < 3; ++i)
      in_camera[i] =
          T(c_[3 * i]) * in_boat[0] + T(c_[3 * i + 1]) * in_boat[1] + T(c_[3 * i + 2]) * in_boat[2];
    if (in_camera[2] < T(1e-3)) return false;  // behind the camera: no projection
    const T x = in_camera[0] / in_camera[2];
    const T y = in_camera[1] / in_camera[2];
    const T r2 = x * x + y * y;
    const T radial = 1.0 + r2 * (camera_.k1 + r2 * (camera_.k2 + r2 * camera_.k3));
    const T xd = x * radial + 2.0 * camera_.p1 * x * y + camera_.p2 * (r2 + 2.0 * x * x);
    const T yd = y * radial + camera_.p1 * (r2 + 2.0 * y * y) + 2.0 * camera_.p2 * x * y;
    residual[0] = (camera_.fx * xd + camera_.cx - pixel_.x()) * inv_sigma_;
    residual[1] = (camera_.fy * yd + camera_.cy - pixel_.y()) * inv_sigma_;
    return true;
  }

  static ceres::CostFunction* Create(const CameraModel& camera,
                                     const Eigen::Matrix3d& camera_from_boat,
                                     const Eigen::Vector2d& pixel, double sigma) {
    return new ceres::AutoDiffCostFunction<ReprojectionCost, 2, 6, 3>(
        new ReprojectionCost(camera, camera_from_boat, pixel, sigma));
  }

  CameraModel camera_;
  Eigen::Vector2d pixel_;
  double c_[9];
  double inv_sigma_;
};

}  // namespace rivage::slam::cost
