#include "core/slam/truth_metrics.h"

#include <cmath>
#include <unordered_map>

namespace rivage::slam {

TruthMetrics EvaluateAgainstTruth(const SlamResult& result,
                                  const std::vector<TruthBoatPose>& truth) {
  std::unordered_map<seq_t, const TruthBoatPose*> by_seq;
  for (const TruthBoatPose& t : truth) by_seq[t.seq] = &t;
  TruthMetrics m;
  double pos2 = 0, head2 = 0, gps2 = 0, compass2 = 0;
  const SlamGraph& g = result.graph;
  for (size_t i = 0; i < g.frames.size(); ++i) {
    const auto it = by_seq.find(g.frames[i].seq);
    if (it == by_seq.end()) {
      ++m.frames_missing;
      continue;
    }
    const TruthBoatPose& t = *it->second;
    const BoatState& s = g.states[i];
    const double dp = std::hypot(s.x() - t.x, s.y() - t.y);
    const double dh = std::abs(WrapAngle(s.yaw() - t.yaw)) * 180.0 / M_PI;
    pos2 += dp * dp;
    head2 += dh * dh;
    m.position_max_m = std::max(m.position_max_m, dp);
    m.heading_max_deg = std::max(m.heading_max_deg, dh);
    const double dg = std::hypot(g.frames[i].gps_x - t.x, g.frames[i].gps_y - t.y);
    const double dc = std::abs(WrapAngle(g.frames[i].compass_yaw - t.yaw)) * 180.0 / M_PI;
    gps2 += dg * dg;
    compass2 += dc * dc;
    ++m.frames;
  }
  if (m.frames > 0) {
    m.position_rmse_m = std::sqrt(pos2 / m.frames);
    m.heading_rmse_deg = std::sqrt(head2 / m.frames);
    m.gps_rmse_m = std::sqrt(gps2 / m.frames);
    m.compass_rmse_deg = std::sqrt(compass2 / m.frames);
  }
  return m;
}

}  // namespace rivage::slam
