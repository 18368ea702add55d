#pragma once

// p_t: the sensor priors on the boat pose x_t = (x, y, z, roll, pitch, yaw). Include only from
// .cc files (Ceres).

#include <vector>

#include <ceres/ceres.h>
#include <ceres/dynamic_autodiff_cost_function.h>

#include "core/slam/cost_functions/rotation.h"

namespace rivage::slam::cost {

// GPS position:   r = ((x - x_gps) / sigma_gps, (y - y_gps) / sigma_gps)
struct GpsPriorCost {
  GpsPriorCost(double gps_x, double gps_y, double sigma)
      : x_(gps_x), y_(gps_y), inv_sigma_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    residual[0] = (pose[0] - T(x_)) * inv_sigma_;
    residual[1] = (pose[1] - T(y_)) * inv_sigma_;
    return true;
  }
  static ceres::CostFunction* Create(double gps_x, double gps_y, double sigma) {
    return new ceres::AutoDiffCostFunction<GpsPriorCost, 2, 6>(
        new GpsPriorCost(gps_x, gps_y, sigma));
  }
  double x_, y_, inv_sigma_;
};

// Compass heading. The compass deviates in turns (the paper: up to 10 degrees at peak motor
// currents, which come with turning): a deviation proportional to the boat's recent yaw rate,
// the yaw rates w_z of v_t, v_{t-1}, ... low-passed with weights a_k (sum 1), with a
// per-survey gain kappa (s) estimated with everything else, saturating smoothly at D (the
// paper's "up to 10 degrees"):
//   dev = D tanh(kappa sum_k a_k w_z,t-k / D)
//   r = wrap(yaw_t + dev - yaw_compass) / sigma_compass
// Parameter blocks: x_t, kappa, then v_t, v_{t-1}, ... (one per weight).
struct CompassPriorCost {
  CompassPriorCost(double yaw, double sigma, double max_deviation, std::vector<double> weights)
      : yaw_(yaw),
        inv_sigma_(1.0 / sigma),
        max_deviation_(max_deviation),
        weights_(std::move(weights)) {}
  template <typename T>
  bool operator()(T const* const* blocks, T* residual) const {
    T rate(0.0);
    for (size_t k = 0; k < weights_.size(); ++k) rate += weights_[k] * blocks[2 + k][5];
    using std::tanh;
    const T deviation = max_deviation_ * tanh(blocks[1][0] * rate / max_deviation_);
    residual[0] = WrappedDifference(blocks[0][5] + deviation, yaw_) * inv_sigma_;
    return true;
  }
  static ceres::CostFunction* Create(double yaw, double sigma, double max_deviation,
                                     const std::vector<double>& weights) {
    auto* cost = new ceres::DynamicAutoDiffCostFunction<CompassPriorCost, 8>(
        new CompassPriorCost(yaw, sigma, max_deviation, weights));
    cost->AddParameterBlock(6);
    cost->AddParameterBlock(1);
    for (size_t k = 0; k < weights.size(); ++k) cost->AddParameterBlock(6);
    cost->SetNumResiduals(1);
    return cost;
  }
  double yaw_, inv_sigma_, max_deviation_;
  std::vector<double> weights_;
};

// A weak prior keeping the compass turn gain near zero unless the data ask for it:
//   r = kappa / sigma_kappa
struct ScalarPriorCost {
  explicit ScalarPriorCost(double sigma) : inv_sigma_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* value, T* residual) const {
    residual[0] = value[0] * inv_sigma_;
    return true;
  }
  static ceres::CostFunction* Create(double sigma) {
    return new ceres::AutoDiffCostFunction<ScalarPriorCost, 1, 1>(new ScalarPriorCost(sigma));
  }
  double inv_sigma_;
};

// The boat floats: the camera stays at the water's height and level up to waves,
//   r = (z / sigma_z, roll / sigma_level, pitch / sigma_level)
struct FloatingPriorCost {
  FloatingPriorCost(double sigma_z, double sigma_level)
      : inv_z_(1.0 / sigma_z), inv_level_(1.0 / sigma_level) {}
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    residual[0] = pose[2] * inv_z_;
    residual[1] = pose[3] * inv_level_;
    residual[2] = pose[4] * inv_level_;
    return true;
  }
  static ceres::CostFunction* Create(double sigma_z, double sigma_level) {
    return new ceres::AutoDiffCostFunction<FloatingPriorCost, 3, 6>(
        new FloatingPriorCost(sigma_z, sigma_level));
  }
  double inv_z_, inv_level_;
};

}  // namespace rivage::slam::cost
