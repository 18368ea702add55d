#include "core/slam/shore_map.h"

#include <limits>

namespace rivage {

int ClassifyLandmarks(const SlamOptions& options, SlamGraph* graph) {
  int shore = 0;
  for (size_t j = 0; j < graph->landmarks.size(); ++j) {
    Landmark& l = graph->landmarks[j];
    if (l.status != LandmarkStatus::kValid) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (const TrackObservation& obs : graph->tracks[j].observations) {
      const BoatState& s = graph->states[obs.frame];
      nearest = std::min(nearest, (l.point - Eigen::Vector3d(s.pose[0], s.pose[1], s.pose[2])).norm());
    }
    if (l.point.z() < -options.water_margin_m) {
      l.cls = LandmarkClass::kWater;
    } else if (nearest > options.sky_distance_m || l.point.z() > options.sky_height_m) {
      l.cls = LandmarkClass::kSky;
    } else {
      l.cls = LandmarkClass::kShore;
      ++shore;
    }
  }
  return shore;
}

}  // namespace rivage
