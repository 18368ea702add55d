#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/survey/survey.h"

namespace rivage::align {

// A frame as the alignment methods see it: where the camera was and which way it looked.
struct PlacedFrame {
  size_t index = 0;  // in its survey's frames
  seq_t seq = 0;
  double t = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // local metres
  double view_yaw = 0.0;                               // optical axis, ENU radians from east
};

// Frames usable for alignment: the camera at its survey pan and tilt, time increasing (a
// repeated GPS reading is kept: its image is fine).
bool UsableForAlignment(const Frame& frame);

// Usable frames placed by GPS and compass (+ pan), one every step_s seconds: the first usable
// frame, then each first usable frame at least step_s after the last one kept (step_s = 0:
// every usable frame). `need_image`: frames without an image are skipped and counted in
// *missing_images (when given).
std::vector<PlacedFrame> SampleFrames(const Survey& survey, double step_s, bool need_image,
                                      int* missing_images = nullptr);

// The absolute difference of two angles, in [0, pi].
double AngleBetween(double a, double b);

// The paper's comparison window (§5.3): within window_m and window_deg.
inline bool InWindow(const PlacedFrame& a, const PlacedFrame& b, double window_m,
                     double window_rad) {
  return (a.position - b.position).squaredNorm() <= window_m * window_m &&
         AngleBetween(a.view_yaw, b.view_yaw) <= window_rad;
}

}  // namespace rivage::align
