#include <cmath>

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include "core/geometry/symphony_pose.h"
#include "core/slam/cost_functions/constant_speed.h"
#include "core/slam/cost_functions/imu_rate.h"
#include "core/slam/cost_functions/motion_model.h"
#include "core/slam/cost_functions/pose_prior.h"
#include "core/slam/cost_functions/reprojection.h"
#include "core/slam/slam_types.h"

namespace rivage {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Evaluates a cost function at the given parameter blocks; fills residuals and, when asked,
// checks the analytic (autodiff) Jacobians against central differences.
std::vector<double> Evaluate(ceres::CostFunction* cost, std::vector<double*> blocks,
                             bool check_jacobians = true) {
  std::vector<double> residuals(cost->num_residuals());
  EXPECT_TRUE(cost->Evaluate(blocks.data(), residuals.data(), nullptr));
  if (check_jacobians) {
    const std::vector<int32_t>& sizes = cost->parameter_block_sizes();
    std::vector<std::vector<double>> jac(sizes.size());
    std::vector<double*> jac_ptr;
    for (size_t b = 0; b < sizes.size(); ++b) {
      jac[b].resize(sizes[b] * residuals.size());
      jac_ptr.push_back(jac[b].data());
    }
    std::vector<double> r(residuals.size()), rp(residuals.size()), rm(residuals.size());
    EXPECT_TRUE(cost->Evaluate(blocks.data(), r.data(), jac_ptr.data()));
    for (size_t b = 0; b < sizes.size(); ++b) {
      for (int k = 0; k < sizes[b]; ++k) {
        const double h = 1e-6, saved = blocks[b][k];
        blocks[b][k] = saved + h;
        cost->Evaluate(blocks.data(), rp.data(), nullptr);
        blocks[b][k] = saved - h;
        cost->Evaluate(blocks.data(), rm.data(), nullptr);
        blocks[b][k] = saved;
        for (size_t i = 0; i < r.size(); ++i) {
          const double numeric = (rp[i] - rm[i]) / (2 * h);
          EXPECT_NEAR(jac[b][i * sizes[b] + k], numeric, 1e-4 * (1.0 + std::abs(numeric)))
              << "block " << b << " parameter " << k << " residual " << i;
        }
      }
    }
  }
  delete cost;
  return residuals;
}

TEST(GpsPrior, WeightsThePositionErrorBySigma) {
  double pose[6] = {10.0, -3.0, 0.2, 0.01, 0.02, 1.0};
  const auto r = Evaluate(slam::cost::GpsPriorCost::Create(9.0, -1.0, 0.5), {pose});
  EXPECT_NEAR(r[0], 2.0, 1e-12);
  EXPECT_NEAR(r[1], -4.0, 1e-12);
}

TEST(CompassPrior, WrapsTheHeadingDifference) {
  double pose[6] = {0, 0, 0, 0, 0, M_PI - 1 * kDeg};
  double kappa = 0.0;
  double velocity[6] = {0.4, 0, 0, 0, 0, 0.0};
  // The compass reads -179 deg: the boat is 2 deg off, not 358.
  const auto r =
      Evaluate(slam::cost::CompassPriorCost::Create(-M_PI + 1 * kDeg, 2 * kDeg, 10 * kDeg, {1.0}),
               {pose, &kappa, velocity});
  EXPECT_NEAR(r[0], -1.0, 1e-9);
}

TEST(CompassPrior, ModelsTheTurnDeviation) {
  // Turning at 2 deg/s then 4 deg/s with a gain of 3 s: the compass leads by
  // 3 * (0.25 * 2 + 0.75 * 4) = 10.5 deg with these low-pass weights.
  double pose[6] = {0, 0, 0, 0, 0, 0.5};
  double kappa = 3.0;
  double v_now[6] = {0.4, 0, 0, 0, 0, 4 * kDeg};
  double v_before[6] = {0.4, 0, 0, 0, 0, 2 * kDeg};
  // Saturating at D = 1 rad: the deviation is tanh(10.5 deg).
  auto r = Evaluate(slam::cost::CompassPriorCost::Create(0.5 + std::tanh(10.5 * kDeg), 1.5 * kDeg,
                                                         1.0, {0.75, 0.25}),
                    {pose, &kappa, v_now, v_before});
  EXPECT_NEAR(r[0], 0.0, 1e-9);
  // A sharp turn (2 rad/s) saturates at D = 10 deg instead of predicting 6 rad.
  v_now[5] = v_before[5] = 2.0;
  r = Evaluate(
      slam::cost::CompassPriorCost::Create(0.5 + 10 * kDeg, 1.5 * kDeg, 10 * kDeg, {0.75, 0.25}),
      {pose, &kappa, v_now, v_before});
  EXPECT_NEAR(r[0], 0.0, 1e-6);
}

TEST(FloatingPrior, PenalisesHeightRollAndPitch) {
  double pose[6] = {5, 5, 0.1, 0.02, -0.04, 3};
  const auto r = Evaluate(slam::cost::FloatingPriorCost::Create(0.05, 0.02), {pose});
  EXPECT_NEAR(r[0], 2.0, 1e-12);
  EXPECT_NEAR(r[1], 1.0, 1e-12);
  EXPECT_NEAR(r[2], -2.0, 1e-12);
}

TEST(ImuRate, MeasuresYawRatePlusBias) {
  double velocity[6] = {0.4, 0, 0, 0.01, 0, 0.05};
  double bias = 0.01;
  // Gyro reads 0.06 = 0.05 + 0.01: no error in yaw; roll rate 0.01 at sigma 0.02 is half.
  auto r = Evaluate(slam::cost::ImuRateCost::Create(0.06, 0.0175, 0.02), {velocity, &bias});
  EXPECT_NEAR(r[0], 0.0, 1e-12);
  EXPECT_NEAR(r[1], 0.5, 1e-12);
  EXPECT_NEAR(r[2], 0.0, 1e-12);
  r = Evaluate(slam::cost::ImuRateCost::Create(0.06 + 0.035, 0.0175, 0.02), {velocity, &bias});
  EXPECT_NEAR(r[0], -2.0, 1e-9);
}

TEST(ConstantSpeed, ScalesVelocityChangeWithTheInterval) {
  double v0[6] = {0.4, 0, 0, 0, 0, 0.01};
  double v1[6] = {0.5, 0.01, 0.02, 0, 0, 0.03};
  // dt = 4 s: sqrt(dt) = 2, so a 0.1 m/s change at sigma 0.05 is one sigma.
  const auto r =
      Evaluate(slam::cost::ConstantSpeedCost::Create(4.0, 0.05, 0.01, 0.02, 0.05), {v0, v1});
  EXPECT_NEAR(r[0], 1.0, 1e-12);
  EXPECT_NEAR(r[2], 0.2, 1e-12);
  EXPECT_NEAR(r[5], 1.0, 1e-12);
  EXPECT_NEAR(r[6], 1.0, 1e-12);
  EXPECT_NEAR(r[7], 0.2, 1e-12);  // sideslip
}

TEST(MotionModel, ExactForConstantBodyVelocity) {
  // A boat turning at 0.1 rad/s with 0.4 m/s forward: over dt it moves along the chord at the
  // mid-interval heading.
  const double dt = 2.0, w = 0.1, v = 0.4, yaw0 = 0.3;
  double pose0[6] = {1.0, 2.0, 0, 0, 0, yaw0};
  double vel0[6] = {v, 0, 0, 0, 0, w};
  const double mid = yaw0 + 0.5 * w * dt;
  double pose1[6] = {
      1.0 + v * dt * std::cos(mid), 2.0 + v * dt * std::sin(mid), 0, 0, 0, yaw0 + w * dt};
  auto r = Evaluate(slam::cost::MotionModelCost::Create(dt, 0.05, 0.005), {pose0, vel0, pose1});
  for (double x : r) EXPECT_NEAR(x, 0.0, 1e-9);
  // 0.1 m too far east at sigma 0.05 sqrt(2) and 1 deg too much yaw.
  pose1[0] += 0.1;
  pose1[5] += 1 * kDeg;
  r = Evaluate(slam::cost::MotionModelCost::Create(dt, 0.05, 0.005), {pose0, vel0, pose1});
  EXPECT_NEAR(r[0], 0.1 / (0.05 * std::sqrt(2.0)), 1e-9);
  EXPECT_NEAR(r[5], 1 * kDeg / (0.005 * std::sqrt(2.0)), 1e-6);
}

TEST(Reprojection, MatchesTheCameraModel) {
  const CameraModel camera = CameraModel::SymphonyAxis();
  slam::BoatState state;
  state.pose[0] = 3.0;
  state.pose[1] = -1.0;
  state.pose[3] = 0.02;
  state.pose[4] = -0.01;
  state.pose[5] = 0.7;
  const Rigid3d world_from_camera =
      slam::WorldFromCamera(state, kSymphonyPanStarboard, kSymphonyTilt);
  // A point 12 m in front, off axis, so distortion matters.
  Eigen::Vector3d point = world_from_camera * Eigen::Vector3d(-3.0, 1.5, 12.0);
  Eigen::Vector2d expected;
  ASSERT_TRUE(camera.Project(world_from_camera.Inverse() * point, &expected));
  const Eigen::Matrix3d camera_from_boat =
      BoatFromCameraRotation(kSymphonyPanStarboard, kSymphonyTilt).transpose();
  const Eigen::Vector2d observed = expected + Eigen::Vector2d(1.5, -2.0);
  const auto r =
      Evaluate(slam::cost::ReprojectionCost::Create(camera, camera_from_boat, observed, 0.5),
               {state.pose, point.data()});
  EXPECT_NEAR(r[0], -3.0, 1e-6);
  EXPECT_NEAR(r[1], 4.0, 1e-6);
}

TEST(Reprojection, RefusesPointsBehindTheCamera) {
  const CameraModel camera = CameraModel::SymphonyAxis();
  slam::BoatState state;
  const Rigid3d world_from_camera =
      slam::WorldFromCamera(state, kSymphonyPanStarboard, kSymphonyTilt);
  Eigen::Vector3d point = world_from_camera * Eigen::Vector3d(0.0, 0.0, -5.0);
  const Eigen::Matrix3d camera_from_boat =
      BoatFromCameraRotation(kSymphonyPanStarboard, kSymphonyTilt).transpose();
  ceres::CostFunction* cost =
      slam::cost::ReprojectionCost::Create(camera, camera_from_boat, {300, 200}, 1.0);
  double residuals[2];
  const double* blocks[] = {state.pose, point.data()};
  EXPECT_FALSE(cost->Evaluate(blocks, residuals, nullptr));
  delete cost;
}

TEST(BoatFrame, CameraComposesWithPanAndTilt) {
  // Level boat: WorldFromCamera must agree with the dataset's convention.
  slam::BoatState state;
  state.pose[0] = 4.0;
  state.pose[1] = 5.0;
  state.pose[5] = -2.0;
  const Rigid3d a = slam::WorldFromCamera(state, kSymphonyPanStarboard, kSymphonyTilt);
  const Rigid3d b = SymphonyWorldFromCamera(4.0, 5.0, -2.0, kSymphonyPanStarboard, kSymphonyTilt);
  EXPECT_LT((a.RotationMatrix() - b.RotationMatrix()).norm(), 1e-12);
  EXPECT_LT((a.translation - b.translation).norm(), 1e-12);
}

}  // namespace
}  // namespace rivage
