#include "core/align/frame_sampling.h"

#include <cmath>

namespace rivage::align {

bool UsableForAlignment(const Frame& frame) {
  return (frame.flags & (kFlagCameraMoving | kFlagTiltUnset | kFlagTimeNotMonotonic)) == 0;
}

std::vector<PlacedFrame> SampleFrames(const Survey& survey, double step_s, bool need_image,
                                      int* missing_images) {
  std::vector<PlacedFrame> out;
  double last = -INFINITY;
  for (size_t k = 0; k < survey.frames.size(); ++k) {
    const Frame& f = survey.frames[k];
    if (!UsableForAlignment(f) || f.t < last + step_s) continue;
    // A sampled instant without an image is skipped (and counted), not replaced by its
    // neighbour: the sampling stays the same for every method.
    last = f.t;
    if (need_image && !f.has_image()) {
      if (missing_images) ++*missing_images;
      continue;
    }
    const Eigen::Vector3d view = survey.ViewDirection(f);
    out.push_back({k, f.seq, f.t, {f.x, f.y}, std::atan2(view.y(), view.x())});
  }
  return out;
}

double AngleBetween(double a, double b) { return std::fabs(std::remainder(a - b, 2.0 * M_PI)); }

}  // namespace rivage::align
