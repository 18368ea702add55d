#include "core/labels/coarse_truth.h"

#include <cmath>
#include <limits>

#include "core/util/error.h"

namespace rivage::labels {

void CoarseStartOptions::Check() const {
  RIVAGE_CHECK(max_angle_deg > 0 && max_angle_deg <= 180,
               "CoarseStartOptions.max_angle_deg must be in (0, 180]");
}

int CoarseStartFrame(const Survey& reference, const Frame& frame, const Survey& target,
                     const CoarseStartOptions& options) {
  options.Check();
  const Eigen::Vector3d axis = reference.ViewDirection(frame);
  const double min_cos = std::cos(options.max_angle_deg * M_PI / 180.0);
  int best = -1, nearest = -1;
  double best_d = std::numeric_limits<double>::infinity(), nearest_d = best_d;
  for (int i = 0; i < static_cast<int>(target.frames.size()); ++i) {
    const Frame& f = target.frames[i];
    const double d = std::hypot(f.x - frame.x, f.y - frame.y);
    if (d < nearest_d) nearest_d = d, nearest = i;
    if (d < best_d && target.ViewDirection(f).dot(axis) >= min_cos) best_d = d, best = i;
  }
  return best >= 0 ? best : nearest;
}

}  // namespace rivage::labels
