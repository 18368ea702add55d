// The path search on synthetic matrices: ridges, speed changes, partial overlap, gaps, and
// optimality against an exhaustive search on small matrices.
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "core/align/sequence_path.h"

namespace rivage::align {
namespace {

// A matrix whose cost is the distance of each cell to the ridge j = ridge(i) (NaN where the
// ridge has no column), plus uniform noise in [0, noise).
std::vector<float> RidgeMatrix(int rows, int cols, const std::function<double(int)>& ridge,
                               double noise = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<float> m(static_cast<size_t>(rows) * cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      m[static_cast<size_t>(i) * cols + j] =
          static_cast<float>(std::min(8.0, std::fabs(j - ridge(i))) + noise * u(rng));
  return m;
}

// The structural rules every path must follow.
void ExpectValidPath(const MatrixPath& p, int rows, int cols, const PathOptions& o) {
  ASSERT_FALSE(p.cells.empty());
  EXPECT_TRUE(p.cells.front().i == 0 || p.cells.front().j == 0);
  EXPECT_TRUE(p.cells.back().i == rows - 1 || p.cells.back().j == cols - 1);
  EXPECT_GE(static_cast<int>(p.cells.size()), std::min(o.min_length, std::min(rows, cols)));
  for (size_t k = 1; k < p.cells.size(); ++k) {
    const int di = p.cells[k].i - p.cells[k - 1].i, dj = p.cells[k].j - p.cells[k - 1].j;
    EXPECT_TRUE((di == 1 && dj >= 1 && dj <= o.max_step) ||
                (dj == 1 && di >= 1 && di <= o.max_step))
        << "step (" << di << ", " << dj << ") at " << k;
  }
}

TEST(SequencePath, FollowsAShiftedRidge) {
  const int rows = 40, cols = 50;
  PathOptions o;
  const std::vector<float> m = RidgeMatrix(
      rows, cols, [](int i) { return i + 7; }, 0.5);
  const MatrixPath p = FindBestPath(m, rows, cols, o);
  ExpectValidPath(p, rows, cols, o);
  for (const PathCell& c : p.cells) EXPECT_EQ(c.j, c.i + 7) << c.i;
  EXPECT_EQ(p.gaps, 0);
  EXPECT_LT(p.mean_cost, 0.5);
}

TEST(SequencePath, FollowsASpeedChangeWithinTheSlopeBand) {
  // B twice as fast for the first 20 rows (two columns per row), then as fast as A.
  const int rows = 60, cols = 90;
  const auto ridge = [](int i) { return i < 20 ? 2.0 * i : 40.0 + (i - 20); };
  const std::vector<float> m = RidgeMatrix(rows, cols, ridge, 0.3, 3);
  PathOptions o;
  const MatrixPath p = FindBestPath(m, rows, cols, o);
  ExpectValidPath(p, rows, cols, o);
  const std::vector<PathCell> matched = RowsOfPath(p, m, cols);
  ASSERT_EQ(matched.size(), 60u);
  for (const PathCell& c : matched) EXPECT_NEAR(c.j, ridge(c.i), 1.0) << c.i;
}

TEST(SequencePath, KeepsToTheSlopeBandWhenTheRidgeIsTooSteep) {
  // A ridge of slope 4 cannot be followed with max_step 2: the path stays within the band.
  const int rows = 30, cols = 120;
  const std::vector<float> m = RidgeMatrix(rows, cols, [](int i) { return 4.0 * i; });
  PathOptions o;
  const MatrixPath p = FindBestPath(m, rows, cols, o);
  ExpectValidPath(p, rows, cols, o);
}

TEST(SequencePath, PartialOverlapStartsAndEndsOnTheBorder) {
  // A's frames 25.. match B's frames 0..: B starts later than A; A ends before B.
  const int rows = 60, cols = 70;
  const auto ridge = [](int i) { return i - 25.0; };
  std::vector<float> m = RidgeMatrix(rows, cols, ridge, 0.2, 5);
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < cols; ++j) m[static_cast<size_t>(i) * cols + j] = NAN;  // no window
  PathOptions o;
  const MatrixPath p = FindBestPath(m, rows, cols, o);
  ExpectValidPath(p, rows, cols, o);
  EXPECT_EQ(p.cells.front().i, 25);
  EXPECT_EQ(p.cells.front().j, 0);
  EXPECT_EQ(p.cells.back().i, rows - 1);
  EXPECT_EQ(p.cells.back().j, rows - 1 - 25);
  EXPECT_EQ(p.gaps, 0);
}

TEST(SequencePath, CrossesAWindowGapAndLeavesItsRowsUnmatched) {
  const int rows = 50, cols = 50;
  std::vector<float> m = RidgeMatrix(
      rows, cols, [](int i) { return i; }, 0.2, 9);
  for (int i = 20; i < 24; ++i)
    for (int j = 0; j < cols; ++j) m[static_cast<size_t>(i) * cols + j] = NAN;
  PathOptions o;
  const MatrixPath p = FindBestPath(m, rows, cols, o);
  ExpectValidPath(p, rows, cols, o);
  EXPECT_GT(p.gaps, 0);
  const std::vector<PathCell> matched = RowsOfPath(p, m, cols);
  // Beside the gap the path may step aside by a column (bigger steps cross fewer gap cells).
  for (const PathCell& c : matched) {
    EXPECT_TRUE(c.i < 20 || c.i >= 24) << c.i;
    EXPECT_NEAR(c.j, c.i, c.i < 17 || c.i > 26 ? 0 : 1) << c.i;
  }
  EXPECT_GE(matched.size(), 44u);
}

TEST(SequencePath, EmptyOrWindowlessMatrixGivesNoPath) {
  PathOptions o;
  EXPECT_TRUE(FindBestPath({}, 0, 0, o).cells.empty());
  EXPECT_TRUE(FindBestPath(std::vector<float>(12, NAN), 3, 4, o).cells.empty());
}

// Every feasible path, by depth-first search: the lowest mean.
double ExhaustiveBest(const std::vector<double>& cost, int rows, int cols, const PathOptions& o) {
  const int length = std::min(o.min_length, std::min(rows, cols));
  double best = INFINITY;
  std::function<void(int, int, double, int)> walk = [&](int i, int j, double sum, int n) {
    sum += cost[static_cast<size_t>(i) * cols + j];
    ++n;
    if ((i == rows - 1 || j == cols - 1) && n >= length) best = std::min(best, sum / n);
    for (int k = 1; k <= o.max_step; ++k) {
      if (i + 1 < rows && j + k < cols) walk(i + 1, j + k, sum, n);
      if (k > 1 && i + k < rows && j + 1 < cols) walk(i + k, j + 1, sum, n);
    }
  };
  for (int i = 0; i < rows; ++i) walk(i, 0, 0.0, 0);
  for (int j = 1; j < cols; ++j) walk(0, j, 0.0, 0);
  return best;
}

TEST(SequencePath, IsOptimalAgainstExhaustiveSearchOnSmallMatrices) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int rows = 3 + trial % 5, cols = 3 + (trial / 5) % 5;
    PathOptions o;
    o.max_step = 1 + trial % 3;
    o.min_length = 1 + trial % 4;
    o.gap_quantile = 0.5;
    std::vector<float> m(static_cast<size_t>(rows) * cols);
    for (float& v : m) v = static_cast<float>(u(rng));
    if (trial % 4 == 0) m[rng() % m.size()] = NAN;
    const MatrixPath p = FindBestPath(m, rows, cols, o);
    ExpectValidPath(p, rows, cols, o);
    std::vector<double> cost(m.size());
    for (size_t k = 0; k < m.size(); ++k) cost[k] = std::isfinite(m[k]) ? m[k] : p.gap_cost;
    double sum = 0;
    for (const PathCell& c : p.cells) sum += cost[static_cast<size_t>(c.i) * cols + c.j];
    EXPECT_NEAR(sum / p.cells.size(), p.mean_cost, 1e-9);
    EXPECT_NEAR(p.mean_cost, ExhaustiveBest(cost, rows, cols, o), 1e-9)
        << "trial " << trial << ": " << rows << "x" << cols << " step " << o.max_step << " length "
        << o.min_length;
  }
}

}  // namespace
}  // namespace rivage::align
