#pragma once

// r_t: the boat's near-constant speed, on v_{t-1} and v_t. Include only from .cc files (Ceres).

#include <cmath>

#include <ceres/ceres.h>

namespace rivage::slam::cost {

// The jets give no odometry, but the boat holds its speed: velocity changes are a random
// walk over the interval dt,
//   r0..2 = (v_t - v_{t-1}) / (sigma_accel sqrt(dt))          (linear, boat frame)
//   r3..5 = (w_t - w_{t-1}) / (sigma_angular_accel sqrt(dt))  (angular)
// a floating boat does not climb, and its hull barely slips sideways (the jets push along it,
// so the heading follows the track):
//   r6 = vz_t / sigma_vz,  r7 = vy_t / sigma_vy
struct ConstantSpeedCost {
  ConstantSpeedCost(double dt, double sigma_accel, double sigma_angular_accel, double sigma_vz,
                    double sigma_vy)
      : inv_linear_(1.0 / (sigma_accel * std::sqrt(dt))),
        inv_angular_(1.0 / (sigma_angular_accel * std::sqrt(dt))),
        inv_vz_(1.0 / sigma_vz),
        inv_vy_(1.0 / sigma_vy) {}
  template <typename T>
  bool operator()(const T* v_prev, const T* v, T* residual) const {
    for (int i = 0; i < 3; ++i) residual[i] = (v[i] - v_prev[i]) * inv_linear_;
    for (int i = 3; i < 6; ++i) residual[i] = (v[i] - v_prev[i]) * inv_angular_;
    residual[6] = v[2] * inv_vz_;
    residual[7] = v[1] * inv_vy_;
    return true;
  }
  static ceres::CostFunction* Create(double dt, double sigma_accel, double sigma_angular_accel,
                                     double sigma_vz, double sigma_vy) {
    return new ceres::AutoDiffCostFunction<ConstantSpeedCost, 8, 6, 6>(
        new ConstantSpeedCost(dt, sigma_accel, sigma_angular_accel, sigma_vz, sigma_vy));
  }
  double inv_linear_, inv_angular_, inv_vz_, inv_vy_;
};

}  // namespace rivage::slam::cost
