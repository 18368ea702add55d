#pragma once

#include <cstdint>
#include <vector>

namespace rivage::cover {

// A set-cover instance: `sets[i]` lists the points (0 .. num_points - 1, each at most once)
// that viewpoint i observes.
struct SetCoverInstance {
  int num_points = 0;
  std::vector<std::vector<int>> sets;
};

// The paper's Algorithm 1 (§6.1), exactly: while some observable point is left, take the one
// observed by the fewest viewpoints, then among the viewpoints observing it the one that
// observes the most points not yet observed; remove what it observes. Ties go to the lower
// index (the point, then the viewpoint), so the result is deterministic. Points that no set
// observes are ignored. Returns the chosen set indices in the order chosen. Throws
// rivage::Error naming the set of a point outside [0, num_points).
std::vector<int> GreedySetCover(const SetCoverInstance& instance);

// The points covered by `chosen` (sorted, distinct).
std::vector<int> CoveredPoints(const SetCoverInstance& instance, const std::vector<int>& chosen);

}  // namespace rivage::cover
