#include "core/slam/frame_selection.h"

#include <algorithm>
#include <cmath>

namespace rivage::slam {

int ChooseFrameStep(const Survey& survey, const SlamOptions& options) {
  if (options.frame_step > 0) return options.frame_step;
  std::vector<double> intervals;
  for (size_t i = 1; i < survey.frames.size(); ++i) {
    const double dt = survey.frames[i].t - survey.frames[i - 1].t;
    if (dt > 0) intervals.push_back(dt);
  }
  if (intervals.empty()) return 1;
  std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
  const double median = intervals[intervals.size() / 2];
  return std::max(1, static_cast<int>(std::ceil(options.auto_step_interval_s / median - 1e-6)));
}

FrameSelection SelectSlamFrames(const Survey& survey, const SlamOptions& options) {
  FrameSelection out;
  out.step = ChooseFrameStep(survey, options);
  // Median row interval, to turn the step into a minimum time between used frames.
  std::vector<double> intervals;
  for (size_t i = 1; i < survey.frames.size(); ++i) {
    const double dt = survey.frames[i].t - survey.frames[i - 1].t;
    if (dt > 0) intervals.push_back(dt);
  }
  double median = 0.0;
  if (!intervals.empty()) {
    std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
    median = intervals[intervals.size() / 2];
  }
  const double min_interval = (out.step - 0.5) * median;

  bool camera_moved = false;  // a panning frame since the last used frame
  for (size_t i = 0; i < survey.frames.size(); ++i) {
    const Frame& f = survey.frames[i];
    const uint32_t blocking =
        f.flags & (kFlagImageMissing | kFlagCameraMoving | kFlagTiltUnset | kFlagTimeNotMonotonic);
    if (blocking) {
      // One reason per row, the most fundamental first.
      const char* reason = (f.flags & kFlagImageMissing)   ? "image_missing"
                           : (f.flags & kFlagCameraMoving) ? "camera_moving"
                           : (f.flags & kFlagTiltUnset)    ? "tilt_unset"
                                                           : "time_not_monotonic";
      ++out.skipped[reason];
      if (f.flags & (kFlagCameraMoving | kFlagTiltUnset)) camera_moved = true;
      continue;
    }
    if (!out.frames.empty() && f.t - out.frames.back().t < min_interval) {
      ++out.skipped["frame_step"];
      continue;
    }
    SlamFrame s;
    s.frame_index = static_cast<frame_t>(i);
    s.seq = f.seq;
    s.t = f.t;
    s.gps_x = f.x;
    s.gps_y = f.y;
    s.has_gps = (f.flags & kFlagGpsRepeat) == 0 || out.frames.empty();
    s.compass_yaw = f.theta;
    s.imu_yaw_rate = f.omega;
    s.pan = f.pan;
    s.tilt = f.tilt;
    if (out.frames.empty()) {
      s.segment = 0;
      out.segments = 1;
    } else {
      const SlamFrame& prev = out.frames.back();
      const bool pan_changed =
          std::abs(s.pan - prev.pan) > 0.01 || std::abs(s.tilt - prev.tilt) > 0.01;
      const bool gap = s.t - prev.t > options.max_gap_s;
      s.segment = prev.segment + ((camera_moved || pan_changed || gap) ? 1 : 0);
      if (s.segment != prev.segment) ++out.segments;
    }
    camera_moved = false;
    out.frames.push_back(s);
  }
  return out;
}

}  // namespace rivage::slam
