#include "core/align/sequence_path.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace rivage::align {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint8_t kStart = 255;

struct Step {
  int di, dj;
};

std::vector<Step> Steps(int max_step) {
  std::vector<Step> steps = {{1, 1}};
  for (int k = 2; k <= max_step; ++k) {
    steps.push_back({1, k});
    steps.push_back({k, 1});
  }
  return steps;
}

double Quantile(std::vector<float> v, double q) {
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// One Dinkelbach step: the feasible path minimising sum(cost - lambda).
struct SumSolver {
  const std::vector<double>& cost;  // gaps already replaced
  int rows, cols, length;
  std::vector<Step> steps;
  std::vector<uint8_t> back;  // per (cell, l): step index * 2 + (previous l was `length`)

  std::vector<PathCell> Solve(double lambda, Feedback* feedback) {
    int max_di = 1;
    for (const Step& s : steps) max_di = std::max(max_di, s.di);
    const int ring = max_di + 1;
    std::vector<double> d(static_cast<size_t>(ring) * cols * length, kInf);
    back.assign(static_cast<size_t>(rows) * cols * length, kStart);
    const auto dp = [&](int i, int j) { return &d[((i % ring) * cols + j) * length]; };
    // The best end on the bottom or right border, noted as the sweep passes (the ring of
    // rows forgets earlier ones).
    double best = kInf;
    int bi = -1, bj = -1;
    for (int i = 0; i < rows; ++i) {
      if (feedback && (i & 63) == 0) {
        feedback->ThrowIfCancelled();
        feedback->SetProgress(static_cast<double>(i) / rows);
      }
      for (int j = 0; j < cols; ++j) {
        double* here = dp(i, j);
        uint8_t* b = &back[(static_cast<size_t>(i) * cols + j) * length];
        const double c = cost[static_cast<size_t>(i) * cols + j] - lambda;
        for (int l = 0; l < length; ++l) here[l] = kInf;
        if (i == 0 || j == 0) {
          here[0] = c;
          b[0] = kStart;
        }
        for (size_t s = 0; s < steps.size(); ++s) {
          const int pi = i - steps[s].di, pj = j - steps[s].dj;
          if (pi < 0 || pj < 0) continue;
          const double* prev = dp(pi, pj);
          for (int l = 1; l < length; ++l) {
            if (prev[l - 1] + c < here[l]) {
              here[l] = prev[l - 1] + c;
              b[l] = static_cast<uint8_t>(s * 2);
            }
          }
          // The capped state: a path already min_length long stays there.
          const int top = length - 1;
          if (prev[top] + c < here[top]) {
            here[top] = prev[top] + c;
            b[top] = static_cast<uint8_t>(s * 2 + 1);
          }
        }
        if ((i == rows - 1 || j == cols - 1) && here[length - 1] < best) {
          best = here[length - 1];
          bi = i;
          bj = j;
        }
      }
    }
    std::vector<PathCell> cells;
    if (bi < 0) return cells;
    int i = bi, j = bj, l = length - 1;
    while (true) {
      cells.push_back({i, j});
      const uint8_t code = back[(static_cast<size_t>(i) * cols + j) * length + l];
      if (code == kStart) break;
      const Step& s = steps[code / 2];
      if (!(code & 1)) --l;
      i -= s.di;
      j -= s.dj;
    }
    std::reverse(cells.begin(), cells.end());
    return cells;
  }
};

}  // namespace

MatrixPath FindBestPath(const std::vector<float>& values, int rows, int cols,
                        const PathOptions& options, Feedback* feedback) {
  options.Check();
  MatrixPath result;
  if (rows <= 0 || cols <= 0) return result;
  std::vector<float> finite;
  for (float v : values)
    if (std::isfinite(v)) finite.push_back(v);
  if (finite.empty()) return result;
  result.gap_cost = Quantile(finite, options.gap_quantile);
  std::vector<double> cost(values.size());
  for (size_t k = 0; k < values.size(); ++k)
    cost[k] = std::isfinite(values[k]) ? values[k] : result.gap_cost;

  const int length = std::min(options.min_length, std::min(rows, cols));
  SumSolver solver{cost, rows, cols, length, Steps(options.max_step), {}};
  const auto mean_of = [&](const std::vector<PathCell>& cells) {
    double sum = 0;
    for (const PathCell& c : cells) sum += cost[static_cast<size_t>(c.i) * cols + c.j];
    return sum / cells.size();
  };
  // Start above every path's mean: the first solve then favours long, cheap paths.
  double lambda = *std::max_element(cost.begin(), cost.end()) + 1.0;
  for (int it = 0; it < options.max_iterations; ++it) {
    std::vector<PathCell> cells = solver.Solve(lambda, feedback);
    ++result.iterations;
    if (cells.empty()) break;
    const double mean = mean_of(cells);
    const bool converged = mean >= lambda - 1e-9 * (1.0 + std::fabs(lambda));
    if (result.cells.empty() || mean < result.mean_cost) {
      result.cells = std::move(cells);
      result.mean_cost = mean;
    }
    if (converged) break;
    lambda = mean;
  }
  for (const PathCell& c : result.cells)
    result.gaps += !std::isfinite(values[static_cast<size_t>(c.i) * cols + c.j]);
  return result;
}

std::vector<PathCell> RowsOfPath(const MatrixPath& path, const std::vector<float>& values,
                                 int cols) {
  std::vector<PathCell> out;
  const auto add = [&](int i, int j) {
    if (std::isfinite(values[static_cast<size_t>(i) * cols + j])) out.push_back({i, j});
  };
  for (size_t k = 0; k < path.cells.size(); ++k) {
    const PathCell& c = path.cells[k];
    add(c.i, c.j);
    if (k + 1 == path.cells.size()) break;
    const PathCell& n = path.cells[k + 1];
    for (int i = c.i + 1; i < n.i; ++i) {
      const double t = static_cast<double>(i - c.i) / (n.i - c.i);
      add(i, static_cast<int>(std::lround(c.j + t * (n.j - c.j))));
    }
  }
  return out;
}

}  // namespace rivage::align
