#include "core/slam/slam_options.h"

#include "core/util/error.h"

namespace rivage::slam {

void TrackerOptions::Check() const {
  RIVAGE_CHECK(max_features > 0, "tracker: max_features must be positive");
  RIVAGE_CHECK(grid_rows > 0 && grid_cols > 0, "tracker: grid_rows and grid_cols must be positive");
  RIVAGE_CHECK(max_per_cell > 0, "tracker: max_per_cell must be positive");
  RIVAGE_CHECK(harris_quality > 0 && harris_quality < 1,
               "tracker: harris_quality must be in (0, 1)");
  RIVAGE_CHECK(min_distance_px >= 0, "tracker: min_distance_px must be >= 0");
  RIVAGE_CHECK(harris_block_size >= 3, "tracker: harris_block_size must be >= 3");
  RIVAGE_CHECK(klt_window >= 5 && klt_window % 2 == 1, "tracker: klt_window must be odd and >= 5");
  RIVAGE_CHECK(klt_levels >= 0, "tracker: klt_levels must be >= 0");
  RIVAGE_CHECK(max_forward_backward_px > 0, "tracker: max_forward_backward_px must be positive");
  RIVAGE_CHECK(border_px >= 0, "tracker: border_px must be >= 0");
  for (double factor : retry_shift_factors) {
    RIVAGE_CHECK(factor > 0, "tracker: retry_shift_factors must be positive");
  }
}

void SlamOptions::Check() const {
  tracker.Check();
  RIVAGE_CHECK(triangulation_iterations >= 0, "slam: triangulation_iterations must be >= 0");
  RIVAGE_CHECK(frame_step >= 0, "slam: frame_step must be >= 0 (0 = automatic)");
  RIVAGE_CHECK(auto_step_interval_s > 0, "slam: auto_step_interval_s must be positive");
  RIVAGE_CHECK(max_gap_s > 0, "slam: max_gap_s must be positive");
  for (double sigma :
       {gps_sigma_m, compass_sigma_rad, height_sigma_m, level_sigma_rad, imu_rate_sigma,
        level_rate_sigma, accel_sigma, angular_accel_sigma, vertical_speed_sigma, sideslip_sigma,
        motion_position_sigma, motion_angle_sigma, pixel_sigma}) {
    RIVAGE_CHECK(sigma > 0, "slam: every sensor standard deviation must be positive");
  }
  RIVAGE_CHECK(compass_lag_s > 0 && compass_turn_gain_sigma_s > 0 && compass_max_deviation_rad > 0,
               "slam: compass_lag_s and compass_turn_gain_sigma_s must be positive");
  RIVAGE_CHECK(
      prior_huber > 0 && motion_huber > 0 && constant_speed_huber > 0 && reprojection_loss_px > 0,
      "slam: robust loss scales must be positive");
  RIVAGE_CHECK(min_track_length >= 2, "slam: min_track_length must be >= 2");
  RIVAGE_CHECK(min_parallax_deg >= 0, "slam: min_parallax_deg must be >= 0");
  RIVAGE_CHECK(min_depth_m > 0 && max_depth_m > min_depth_m,
               "slam: need 0 < min_depth_m < max_depth_m");
  RIVAGE_CHECK(
      max_initial_error_px > 0 && max_landmark_error_px > 0 && max_observation_error_px > 0,
      "slam: error thresholds must be positive");
  RIVAGE_CHECK(window_frames >= 10, "slam: window_frames must be >= 10");
  RIVAGE_CHECK(window_overlap >= 0 && window_overlap < window_frames,
               "slam: window_overlap must be in [0, window_frames)");
  RIVAGE_CHECK(window_iterations > 0 && global_iterations > 0,
               "slam: iteration counts must be positive");
  RIVAGE_CHECK(num_threads > 0, "slam: num_threads must be positive");
  landmarks.Check();
}

}  // namespace rivage::slam
