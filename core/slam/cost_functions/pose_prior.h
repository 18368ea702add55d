#pragma once

// p_t: the sensor priors on the boat pose x_t = (x, y, z, roll, pitch, yaw). Include only from
// .cc files (Ceres).

#include <ceres/ceres.h>

#include "core/slam/cost_functions/rotation.h"

namespace rivage::slam_cost {

// GPS position:   r = ((x - x_gps) / sigma_gps, (y - y_gps) / sigma_gps)
struct GpsPriorCost {
  GpsPriorCost(double gps_x, double gps_y, double sigma) : x_(gps_x), y_(gps_y), inv_sigma_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    residual[0] = (pose[0] - T(x_)) * inv_sigma_;
    residual[1] = (pose[1] - T(y_)) * inv_sigma_;
    return true;
  }
  static ceres::CostFunction* Create(double gps_x, double gps_y, double sigma) {
    return new ceres::AutoDiffCostFunction<GpsPriorCost, 2, 6>(new GpsPriorCost(gps_x, gps_y, sigma));
  }
  double x_, y_, inv_sigma_;
};

// Compass heading: r = wrap(yaw - yaw_compass) / sigma_compass
struct CompassPriorCost {
  CompassPriorCost(double yaw, double sigma) : yaw_(yaw), inv_sigma_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    residual[0] = WrappedDifference(pose[5], yaw_) * inv_sigma_;
    return true;
  }
  static ceres::CostFunction* Create(double yaw, double sigma) {
    return new ceres::AutoDiffCostFunction<CompassPriorCost, 1, 6>(new CompassPriorCost(yaw, sigma));
  }
  double yaw_, inv_sigma_;
};

// The boat floats: the camera stays at the water's height and level up to waves,
//   r = (z / sigma_z, roll / sigma_level, pitch / sigma_level)
struct FloatingPriorCost {
  FloatingPriorCost(double sigma_z, double sigma_level) : inv_z_(1.0 / sigma_z), inv_level_(1.0 / sigma_level) {}
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    residual[0] = pose[2] * inv_z_;
    residual[1] = pose[3] * inv_level_;
    residual[2] = pose[4] * inv_level_;
    return true;
  }
  static ceres::CostFunction* Create(double sigma_z, double sigma_level) {
    return new ceres::AutoDiffCostFunction<FloatingPriorCost, 3, 6>(new FloatingPriorCost(sigma_z, sigma_level));
  }
  double inv_z_, inv_level_;
};

}  // namespace rivage::slam_cost
