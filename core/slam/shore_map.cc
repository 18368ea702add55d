#include "core/slam/shore_map.h"

#include <limits>

namespace rivage::slam {

int ClassifyLandmarks(const SlamOptions& options, SlamGraph* graph) {
  int shore = 0;
  for (size_t j = 0; j < graph->landmarks.size(); ++j) {
    Landmark& l = graph->landmarks[j];
    if (l.status != LandmarkStatus::kValid) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (const TrackObservation& obs : graph->tracks[j].observations) {
      const BoatState& s = graph->states[obs.frame];
      nearest =
          std::min(nearest, (l.point - Eigen::Vector3d(s.pose[0], s.pose[1], s.pose[2])).norm());
    }
    l.cls = ClassifyLandmark(l.point, nearest, options.landmarks);
    shore += l.cls == LandmarkClass::kShore;
  }
  return shore;
}

}  // namespace rivage::slam
