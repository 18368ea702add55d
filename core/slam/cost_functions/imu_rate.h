#pragma once

// q_t: the IMU's angular-velocity constraint on v_t = (vx, vy, vz, wx, wy, wz). Include only
// from .cc files (Ceres).

#include <ceres/ceres.h>

namespace rivage::slam::cost {

// The gyro reads the yaw rate plus a slowly varying bias b (one per survey, estimated):
//   r0 = (wz + b - omega_imu) / sigma_imu
// and a floating boat barely rolls or pitches:
//   r1 = wx / sigma_level_rate,  r2 = wy / sigma_level_rate
struct ImuRateCost {
  ImuRateCost(double omega, double sigma, double sigma_level_rate)
      : omega_(omega), inv_sigma_(1.0 / sigma), inv_level_(1.0 / sigma_level_rate) {}
  template <typename T>
  bool operator()(const T* velocity, const T* bias, T* residual) const {
    residual[0] = (velocity[5] + bias[0] - T(omega_)) * inv_sigma_;
    residual[1] = velocity[3] * inv_level_;
    residual[2] = velocity[4] * inv_level_;
    return true;
  }
  static ceres::CostFunction* Create(double omega, double sigma, double sigma_level_rate) {
    return new ceres::AutoDiffCostFunction<ImuRateCost, 3, 6, 1>(
        new ImuRateCost(omega, sigma, sigma_level_rate));
  }
  double omega_, inv_sigma_, inv_level_;
};

}  // namespace rivage::slam::cost
