// The one translation unit that builds Ceres problems for SLAM.
#include <algorithm>
#include <cmath>

#include <ceres/ceres.h>

#include "core/geometry/symphony_pose.h"
#include "core/slam/cost_functions/constant_speed.h"
#include "core/slam/cost_functions/imu_rate.h"
#include "core/slam/cost_functions/motion_model.h"
#include "core/slam/cost_functions/pose_prior.h"
#include "core/slam/cost_functions/reprojection.h"
#include "core/slam/slam_graph.h"

namespace rivage::slam {

void InitialiseStatesFromSensors(SlamGraph* graph, double velocity_window_s) {
  std::vector<SlamFrame>& frames = graph->frames;
  const int n = static_cast<int>(frames.size());
  graph->states.assign(n, BoatState());
  // Positions: GPS where fresh, linear interpolation in time over stale readings.
  std::vector<int> fresh;
  for (int i = 0; i < n; ++i)
    if (frames[i].has_gps) fresh.push_back(i);
  for (int i = 0; i < n; ++i) {
    double x = frames[i].gps_x, y = frames[i].gps_y;
    if (!frames[i].has_gps && !fresh.empty()) {
      const auto next = std::lower_bound(fresh.begin(), fresh.end(), i);
      if (next == fresh.end()) {
        x = frames[fresh.back()].gps_x, y = frames[fresh.back()].gps_y;
      } else if (next == fresh.begin()) {
        x = frames[*next].gps_x, y = frames[*next].gps_y;
      } else {
        const SlamFrame& a = frames[*(next - 1)];
        const SlamFrame& b = frames[*next];
        const double w = b.t > a.t ? (frames[i].t - a.t) / (b.t - a.t) : 0.0;
        x = a.gps_x + w * (b.gps_x - a.gps_x);
        y = a.gps_y + w * (b.gps_y - a.gps_y);
      }
    }
    BoatState& s = graph->states[i];
    s.pose[0] = x;
    s.pose[1] = y;
    // Compass, unwrapped so the yaw is continuous along the survey.
    s.pose[5] = i == 0 ? frames[0].compass_yaw
                       : graph->states[i - 1].pose[5] +
                             WrapAngle(frames[i].compass_yaw - frames[i - 1].compass_yaw);
  }
  // Velocity: GPS displacement over a window, expressed in the boat frame.
  for (int i = 0; i < n; ++i) {
    int a = i, b = i;
    while (a > 0 && frames[i].t - frames[a - 1].t <= velocity_window_s) --a;
    while (b + 1 < n && frames[b + 1].t - frames[i].t <= velocity_window_s) ++b;
    BoatState& s = graph->states[i];
    if (b > a && frames[b].t > frames[a].t) {
      const double dt = frames[b].t - frames[a].t;
      const Eigen::Vector2d v((graph->states[b].pose[0] - graph->states[a].pose[0]) / dt,
                              (graph->states[b].pose[1] - graph->states[a].pose[1]) / dt);
      const double c = std::cos(s.pose[5]), sn = std::sin(s.pose[5]);
      s.velocity[0] = c * v.x() + sn * v.y();
      s.velocity[1] = -sn * v.x() + c * v.y();
    }
    // Yaw rate from the compass over the same window: a gyro spike (a sharp turn between two
    // frames) would otherwise start the motion model off by whole turns.
    if (b > a && frames[b].t > frames[a].t) {
      s.velocity[5] =
          (graph->states[b].pose[5] - graph->states[a].pose[5]) / (frames[b].t - frames[a].t);
    }
  }
}

SolveStats SolveSlamGraph(const SlamOptions& options, int first, int last, int max_iterations,
                          SlamGraph* graph) {
  SolveStats stats;
  first = std::max(first, 0);
  last = std::min<int>(last, static_cast<int>(graph->frames.size()));
  if (last <= first) return stats;

  ceres::Problem::Options problem_options;
  // Cost functions and losses are created per residual; the problem owns them.
  ceres::Problem problem(problem_options);
  auto* ordering = new ceres::ParameterBlockOrdering;

  const double huber = options.prior_huber;
  for (int i = first; i < last; ++i) {
    const SlamFrame& f = graph->frames[i];
    BoatState& s = graph->states[i];
    problem.AddParameterBlock(s.pose, 6);
    problem.AddParameterBlock(s.velocity, 6);
    ordering->AddElementToGroup(s.pose, 1);
    ordering->AddElementToGroup(s.velocity, 1);
    // p_t
    if (f.has_gps) {
      problem.AddResidualBlock(cost::GpsPriorCost::Create(f.gps_x, f.gps_y, options.gps_sigma_m),
                               new ceres::HuberLoss(huber), s.pose);
    }
    {
      // Low-pass weights over this and earlier frames in the window (exponential, lag tau).
      std::vector<double> weights;
      std::vector<double*> blocks = {s.pose, &graph->compass_turn_gain};
      double total = 0.0;
      for (int k = i; k >= first && k > i - 8; --k) {
        const double age = f.t - graph->frames[k].t;
        if (k < i && !(age > 0 && age <= 4 * options.compass_lag_s)) break;
        const double span = k > first ? graph->frames[k].t - graph->frames[k - 1].t : 1.0;
        weights.push_back(std::exp(-age / options.compass_lag_s) * std::max(span, 1e-3));
        blocks.push_back(graph->states[k].velocity);
        total += weights.back();
      }
      for (double& w : weights) w /= total;
      problem.AddResidualBlock(
          cost::CompassPriorCost::Create(f.compass_yaw, options.compass_sigma_rad,
                                         options.compass_max_deviation_rad, weights),
          new ceres::HuberLoss(huber), blocks);
    }
    problem.AddResidualBlock(
        cost::FloatingPriorCost::Create(options.height_sigma_m, options.level_sigma_rad), nullptr,
        s.pose);
    // q_t
    problem.AddResidualBlock(
        cost::ImuRateCost::Create(f.imu_yaw_rate, options.imu_rate_sigma, options.level_rate_sigma),
        new ceres::CauchyLoss(options.motion_huber), s.velocity, &graph->imu_bias);
    if (i == first) continue;
    const double dt = f.t - graph->frames[i - 1].t;
    if (!(dt > 0.0 && dt <= options.max_gap_s)) continue;
    BoatState& prev = graph->states[i - 1];
    // r_t
    problem.AddResidualBlock(
        cost::ConstantSpeedCost::Create(dt, options.accel_sigma, options.angular_accel_sigma,
                                        options.vertical_speed_sigma, options.sideslip_sigma),
        new ceres::HuberLoss(options.constant_speed_huber), prev.velocity, s.velocity);
    // u_t
    problem.AddResidualBlock(cost::MotionModelCost::Create(dt, options.motion_position_sigma,
                                                           options.motion_angle_sigma),
                             new ceres::HuberLoss(options.motion_huber), prev.pose, prev.velocity,
                             s.pose);
  }
  ordering->AddElementToGroup(&graph->imu_bias, 1);
  ordering->AddElementToGroup(&graph->compass_turn_gain, 1);
  problem.AddResidualBlock(cost::ScalarPriorCost::Create(options.compass_turn_gain_sigma_s),
                           nullptr, &graph->compass_turn_gain);
  if (!options.estimate_compass_turn_gain)
    problem.SetParameterBlockConstant(&graph->compass_turn_gain);

  // m_t^j, landmarks first in the elimination order.
  std::vector<Eigen::Matrix3d> camera_from_boat(last - first);
  for (int i = first; i < last; ++i) {
    camera_from_boat[i - first] =
        BoatFromCameraRotation(graph->frames[i].pan, graph->frames[i].tilt).transpose();
  }
  for (size_t j = 0; j < graph->tracks.size(); ++j) {
    Landmark& landmark = graph->landmarks[j];
    if (landmark.status != LandmarkStatus::kValid) continue;
    const FeatureTrack& track = graph->tracks[j];
    int in_window = 0;
    for (size_t k = 0; k < track.observations.size(); ++k) {
      const int frame = track.observations[k].frame;
      in_window += landmark.inlier[k] && frame >= first && frame < last;
    }
    if (in_window < 2) continue;
    ++stats.landmarks;
    for (size_t k = 0; k < track.observations.size(); ++k) {
      const TrackObservation& obs = track.observations[k];
      if (!landmark.inlier[k] || obs.frame < first || obs.frame >= last) continue;
      problem.AddResidualBlock(
          cost::ReprojectionCost::Create(graph->camera, camera_from_boat[obs.frame - first],
                                         obs.pixel, options.pixel_sigma),
          new ceres::CauchyLoss(options.reprojection_loss_px / options.pixel_sigma),
          graph->states[obs.frame].pose, landmark.point.data());
      ++stats.observations;
    }
    ordering->AddElementToGroup(landmark.point.data(), 0);
  }

  ceres::Solver::Options solver;
  solver.linear_solver_type =
      stats.landmarks > 0 ? ceres::SPARSE_SCHUR : ceres::SPARSE_NORMAL_CHOLESKY;
  if (stats.landmarks > 0) {
    solver.linear_solver_ordering.reset(ordering);
  } else {
    delete ordering;
  }
  solver.max_num_iterations = max_iterations;
  solver.num_threads = options.num_threads;
  solver.function_tolerance = 1e-5;
  solver.minimizer_progress_to_stdout = false;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  stats.iterations = static_cast<int>(summary.iterations.size());
  stats.initial_cost = summary.initial_cost;
  stats.final_cost = summary.final_cost;
  stats.usable = summary.IsSolutionUsable();
  return stats;
}

}  // namespace rivage::slam
