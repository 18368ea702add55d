#pragma once

#include <vector>

#include "core/geometry/landmark_class.h"

namespace rivage::slam {

// The visual front end of paper §5.1: Harris corners from a roughly uniform grid, tracked
// with pyramidal KLT for as long as they last.
struct TrackerOptions {
  // Up to this many corners per image (the paper's 300).
  int max_features = 300;
  // The detection grid: rows x columns of cells over the image (the paper's 12 x 20).
  int grid_rows = 12;
  int grid_cols = 20;
  // An empty cell first gets ceil(max_features / cells) corners; while the budget is not
  // spent (sky and water have none), textured empty cells take up to this many.
  int max_per_cell = 6;
  // goodFeaturesToTrack with the Harris measure: relative quality and minimum spacing (px).
  double harris_quality = 0.01;
  double min_distance_px = 8.0;
  int harris_block_size = 5;
  double harris_k = 0.04;
  // Pyramidal Lucas-Kanade: window (px) and pyramid levels above the image.
  int klt_window = 21;
  int klt_levels = 3;
  // A track survives a frame only when tracking back lands within this (px, of the image as
  // read) of where it started. 0.5 rather than 1: slipping tracks (probably along occluding
  // branches) passed at 1 px (after-optimisation error 0.5-0.86 -> 0.41-0.68 px on the
  // simulator, heading on the tiny surveys 0.77 -> 0.69 deg).
  double max_forward_backward_px = 0.5;
  // Corners closer than this to the border (px) are not used: KLT is unreliable there.
  int border_px = 8;
  // Features KLT loses from a zero start are tried again from these multiples of the 90th
  // percentile of the tracked features' horizontal shift (near shore moves farthest).
  std::vector<double> retry_shift_factors = {1.5, 2.5};

  void Check() const;
};

// Sensor precisions and solver settings of the factor graph (Fig. 6 of the paper). The
// defaults are the boat's sensors as the paper describes them (GPS fluctuations up to
// ~2.5 m, compass deviations up to ~10 degrees, IMU within 1 deg/s after bias removal).
struct SlamOptions {
  TrackerOptions tracker;

  // Use every frame_step-th row of the survey; 0 chooses a step that gives at least
  // auto_step_interval_s between used frames (the paper down-samples its 10 fps by 5-10).
  int frame_step = 0;
  double auto_step_interval_s = 0.5;
  // Consecutive used frames further apart than this (s) are not linked by the motion
  // model, and tracks break across the gap.
  double max_gap_s = 10.0;

  // p_t: GPS position (per axis, m) and compass heading (rad) standard deviations; the boat
  // floats, so height, roll and pitch get a prior too ("on the water").
  double gps_sigma_m = 1.0;
  double compass_sigma_rad = 0.026;  // 1.5 degrees
  double height_sigma_m = 0.05;
  double level_sigma_rad = 0.02;
  // The compass deviates in turns by a gain (s) times the boat's yaw rate low-passed over
  // compass_lag_s (up to 8 frames back); the gain is estimated per survey (prior:
  // 0 +- compass_turn_gain_sigma_s).
  bool estimate_compass_turn_gain = true;
  double compass_lag_s = 3.0;
  double compass_turn_gain_sigma_s = 10.0;
  double compass_max_deviation_rad = 0.175;  // 10 degrees
  // Huber scale of the GPS and compass priors in standard deviations: only gross failures
  // (the turn deviation is modelled, biased GPS stretches of 1-1.5 m are within the scale).
  double prior_huber = 5.0;
  // q_t: IMU yaw rate (rad/s) and roll/pitch rates of a floating boat (rad/s).
  double imu_rate_sigma = 0.0175;  // 1 deg/s
  double level_rate_sigma = 0.02;
  // r_t: near-constant speed: change of the linear (m/s) and angular (rad/s) velocity per
  // square root of a second, the vertical speed of a floating boat and its sideways slip
  // (m/s; the jets push along the hull).
  double accel_sigma = 0.002;
  double angular_accel_sigma = 0.02;
  double vertical_speed_sigma = 0.02;
  double sideslip_sigma = 0.05;
  // u_t: the motion model's error per square root of a second, position (m) and angle (rad).
  // The velocity is a state per frame, so the model only has to hold over one interval: a
  // hull at 0.4 m/s is off a constant-velocity step by millimetres. A looser position term
  // (it was 5 cm) let vision trade yaw for an along-track shift (sideways camera) and cost
  // heading on the tiny surveys (docs/benchmarks.md, "SLAM").
  double motion_position_sigma = 0.01;
  double motion_angle_sigma = 0.005;

  // Robust scale (standard deviations) of q_t (Cauchy) and u_t (Huber): a sharp turn (a
  // corner of the route) breaks the constant-rate model for one interval and the gyro then
  // reads far off it.
  double motion_huber = 3.0;
  // Huber scale of r_t (standard deviations of its 8-residual block): at a corner of the
  // route the boat turns ~100 degrees between two frames 3 s apart, a jump of the yaw rate
  // the random walk cannot follow; unbounded, it dragged that frame's yaw 48 degrees off
  // (demo 140314) rather than let the rate jump.
  double constant_speed_huber = 5.0;

  // m_t^j: feature position standard deviation (px) and the robust (Cauchy) loss scale (px).
  double pixel_sigma = 1.0;
  double reprojection_loss_px = 2.0;

  // Degenerate landmarks: fewer observations, less parallax (deg), closer than min_depth_m
  // or behind a camera, mean reprojection error above max_landmark_error_px (after
  // optimisation) or above max_initial_error_px (triangulated from the sensor poses).
  // Landmarks are triangulated as the point nearest all rays, then refined by this many
  // damped Gauss-Newton steps on their reprojection error (0: the midpoint alone).
  int triangulation_iterations = 10;
  int min_track_length = 3;
  double min_parallax_deg = 1.0;
  double min_depth_m = 0.5;
  double max_depth_m = 500.0;
  double max_initial_error_px = 60.0;
  double max_landmark_error_px = 6.0;
  // Observations farther than this from their landmark after optimisation are dropped
  // (occlusions between branches make KLT jump) and the graph is solved again.
  double max_observation_error_px = 8.0;

  // Long surveys: windows of this many frames, overlapping by window_overlap, are solved in
  // turn, then the whole survey once more starting from their result.
  int window_frames = 300;
  int window_overlap = 60;
  int window_iterations = 30;
  int global_iterations = 30;
  int num_threads = 2;

  // Shore map (paper §6.2): the landmark classes, by the rule the shore mask uses too.
  LandmarkRule landmarks;

  void Check() const;
};

}  // namespace rivage::slam
