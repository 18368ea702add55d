#pragma once

// u_t: the motion model linking x_{t-1}, v_{t-1} and x_t. Include only from .cc files (Ceres).

#include <cmath>

#include <ceres/ceres.h>

#include "core/slam/cost_functions/rotation.h"

namespace rivage::slam::cost {

// With R = R(roll, pitch, yaw) and p the boat's position, the boat moves for dt with the
// constant body velocity (v, w) of v_{t-1}:
//   R_pred = R_{t-1} exp(w dt)
//   p_pred = p_{t-1} + R_{t-1} exp(w dt / 2) v dt        (mid-interval heading)
//   r0..2  = (p_t - p_pred) / (sigma_p sqrt(dt))
//   r3..5  = log(R_pred^T R_t) / (sigma_r sqrt(dt))
struct MotionModelCost {
  MotionModelCost(double dt, double sigma_position, double sigma_angle)
      : dt_(dt),
        inv_p_(1.0 / (sigma_position * std::sqrt(dt))),
        inv_r_(1.0 / (sigma_angle * std::sqrt(dt))) {}

  template <typename T>
  bool operator()(const T* pose_prev, const T* v_prev, const T* pose, T* residual) const {
    T r_prev[9], r_cur[9];
    EulerToRotation(pose_prev + 3, r_prev);
    EulerToRotation(pose + 3, r_cur);
    const T w_dt[3] = {v_prev[3] * dt_, v_prev[4] * dt_, v_prev[5] * dt_};
    const T w_half[3] = {w_dt[0] * 0.5, w_dt[1] * 0.5, w_dt[2] * 0.5};
    T delta[9], half[9], r_pred[9], r_mid[9];
    ExpRotation(w_dt, delta);
    ExpRotation(w_half, half);
    MatMul(r_prev, delta, r_pred);
    MatMul(r_prev, half, r_mid);
    const T v_dt[3] = {v_prev[0] * dt_, v_prev[1] * dt_, v_prev[2] * dt_};
    T step[3];
    MatVec(r_mid, v_dt, step);
    for (int i = 0; i < 3; ++i) residual[i] = (pose[i] - pose_prev[i] - step[i]) * inv_p_;
    T error[9], w_err[3];
    MatTransposeMul(r_pred, r_cur, error);
    LogRotation(error, w_err);
    for (int i = 0; i < 3; ++i) residual[3 + i] = w_err[i] * inv_r_;
    return true;
  }
  static ceres::CostFunction* Create(double dt, double sigma_position, double sigma_angle) {
    return new ceres::AutoDiffCostFunction<MotionModelCost, 6, 6, 6, 6>(
        new MotionModelCost(dt, sigma_position, sigma_angle));
  }
  double dt_, inv_p_, inv_r_;
};

}  // namespace rivage::slam::cost
