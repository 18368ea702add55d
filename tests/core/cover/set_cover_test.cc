#include "core/cover/set_cover.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/util/error.h"

namespace rivage::cover {
namespace {

uint64_t Mask(const std::vector<int>& points) {
  uint64_t m = 0;
  for (int p : points) m |= uint64_t{1} << p;
  return m;
}

// The exact minimum by exhaustive search over subsets, smallest first (<= 20 sets).
int ExactMinimum(const SetCoverInstance& instance) {
  const int n = static_cast<int>(instance.sets.size());
  std::vector<uint64_t> masks;
  uint64_t all = 0;
  for (const auto& s : instance.sets) {
    masks.push_back(Mask(s));
    all |= masks.back();
  }
  int best = n;
  for (uint32_t subset = 0; subset < (1u << n); ++subset) {
    const int size = __builtin_popcount(subset);
    if (size >= best) continue;
    uint64_t covered = 0;
    for (int i = 0; i < n; ++i)
      if (subset & (1u << i)) covered |= masks[i];
    if (covered == all) best = size;
  }
  return best;
}

double Harmonic(int n) {
  double h = 0;
  for (int i = 1; i <= n; ++i) h += 1.0 / i;
  return h;
}

TEST(SetCover, FollowsAlgorithm1OnAHandInstance) {
  // Points 2 and 3 are seen by S1 alone, so S1 comes first; point 0 is then left, seen by
  // S0 (gain 1) and S3 (gain 2: points 0 and 5): S3.
  SetCoverInstance instance{6, {{0, 1}, {1, 2, 3, 4}, {4, 5}, {0, 5}}};
  EXPECT_EQ(GreedySetCover(instance), (std::vector<int>{1, 3}));
}

TEST(SetCover, TiesGoToTheLowerIndexAndUnobservablePointsAreIgnored) {
  // Point 3 is in no set: it cannot be covered and must not stop the loop.
  SetCoverInstance instance{4, {{0, 1}, {0, 1}, {2}, {2}}};
  EXPECT_EQ(GreedySetCover(instance), (std::vector<int>{0, 2}));
  EXPECT_EQ(CoveredPoints(instance, {0, 2}), (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(GreedySetCover(SetCoverInstance{0, {}}).empty());
}

TEST(SetCover, RejectsPointsOutsideTheRange) {
  try {
    GreedySetCover(SetCoverInstance{3, {{0}, {1, 3}}});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "set cover: set 1 holds point 3, outside [0, 3)");
  }
}

// Random instances: greedy covers everything coverable, is never below the exact minimum,
// and stays within the greedy bound H(largest set). Prints the mean ratio (docs/viewset.md).
void CompareWithExact(const char* kind, bool intervals) {
  std::mt19937 rng(intervals ? 11 : 7);
  double ratio_sum = 0, worst = 1;
  int optimal = 0;
  const int kInstances = 300;
  for (int k = 0; k < kInstances; ++k) {
    SetCoverInstance instance;
    instance.num_points = std::uniform_int_distribution<int>(8, 40)(rng);
    const int sets = std::uniform_int_distribution<int>(6, 16)(rng);
    size_t largest = 1;
    for (int s = 0; s < sets; ++s) {
      std::vector<int> set;
      if (intervals) {  // a camera's stretch of a straight shore
        const int len = std::uniform_int_distribution<int>(2, 9)(rng);
        const int start = std::uniform_int_distribution<int>(0, instance.num_points - 1)(rng);
        for (int p = start; p < std::min(instance.num_points, start + len); ++p) set.push_back(p);
      } else {
        for (int p = 0; p < instance.num_points; ++p)
          if (std::bernoulli_distribution(0.2)(rng)) set.push_back(p);
      }
      largest = std::max(largest, set.size());
      instance.sets.push_back(set);
    }
    std::vector<int> coverable;
    for (const auto& s : instance.sets) coverable.insert(coverable.end(), s.begin(), s.end());
    std::sort(coverable.begin(), coverable.end());
    coverable.erase(std::unique(coverable.begin(), coverable.end()), coverable.end());
    const std::vector<int> greedy = GreedySetCover(instance);
    ASSERT_EQ(CoveredPoints(instance, greedy), coverable);
    const int exact = ExactMinimum(instance);
    ASSERT_GE(static_cast<int>(greedy.size()), exact);
    ASSERT_LE(greedy.size(), exact * Harmonic(static_cast<int>(largest)) + 1e-9);
    const double ratio = exact > 0 ? double(greedy.size()) / exact : 1.0;
    ratio_sum += ratio;
    worst = std::max(worst, ratio);
    optimal += static_cast<int>(greedy.size()) == exact;
  }
  std::printf("%s: %d instances, greedy / exact mean %.3f, worst %.3f, optimal in %d\n", kind,
              kInstances, ratio_sum / kInstances, worst, optimal);
  EXPECT_LT(ratio_sum / kInstances, 1.5);
}

TEST(SetCover, GreedyAgainstExhaustiveOnRandomSets) { CompareWithExact("random sets", false); }
TEST(SetCover, GreedyAgainstExhaustiveOnShoreIntervals) { CompareWithExact("intervals", true); }

}  // namespace
}  // namespace rivage::cover
