#include "core/cover/set_cover.h"

#include <algorithm>
#include <string>

#include "core/util/error.h"

namespace rivage::cover {

std::vector<int> GreedySetCover(const SetCoverInstance& instance) {
  const int n = instance.num_points;
  RIVAGE_CHECK(n >= 0, "set cover: negative point count");
  // Who observes each point (the paper's "least observed" counts viewpoints, which never
  // change while sets are chosen, so one sort up front gives the order of Algorithm 1).
  std::vector<int> observers(n, 0);
  for (size_t s = 0; s < instance.sets.size(); ++s) {
    for (int p : instance.sets[s]) {
      RIVAGE_CHECK(p >= 0 && p < n, "set cover: set " + std::to_string(s) + " holds point " +
                                        std::to_string(p) + ", outside [0, " + std::to_string(n) +
                                        ")");
      ++observers[p];
    }
  }
  std::vector<int> offset(n + 1, 0);
  for (int p = 0; p < n; ++p) offset[p + 1] = offset[p] + observers[p];
  std::vector<int> sets_of(offset[n]);
  std::vector<int> fill(offset.begin(), offset.end() - 1);
  for (size_t s = 0; s < instance.sets.size(); ++s)
    for (int p : instance.sets[s]) sets_of[fill[p]++] = static_cast<int>(s);

  std::vector<int> order;
  order.reserve(n);
  for (int p = 0; p < n; ++p)
    if (observers[p] > 0) order.push_back(p);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return observers[a] < observers[b]; });

  std::vector<char> observed(n, 0);
  std::vector<int> chosen;
  for (int p : order) {
    if (observed[p]) continue;
    int best = -1;
    int best_gain = -1;
    for (int i = offset[p]; i < offset[p + 1]; ++i) {
      const int s = sets_of[i];
      int gain = 0;
      for (int q : instance.sets[s]) gain += !observed[q];
      if (gain > best_gain) {  // strict: the lower index wins a tie
        best_gain = gain;
        best = s;
      }
    }
    for (int q : instance.sets[best]) observed[q] = 1;
    chosen.push_back(best);
  }
  return chosen;
}

std::vector<int> CoveredPoints(const SetCoverInstance& instance, const std::vector<int>& chosen) {
  std::vector<int> points;
  for (int s : chosen) {
    RIVAGE_CHECK(s >= 0 && static_cast<size_t>(s) < instance.sets.size(),
                 "set cover: no set " + std::to_string(s));
    points.insert(points.end(), instance.sets[s].begin(), instance.sets[s].end());
  }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

}  // namespace rivage::cover
