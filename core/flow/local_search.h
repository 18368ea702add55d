#pragma once

#include <functional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/flow/sift_flow.h"

namespace rivage {
class Feedback;
}  // namespace rivage

namespace rivage::flow {

// The paper's local search (§6.2): SIFT Flow seldom aligns the two coarsely matched frames
// directly, so frames at small time offsets around both candidates are tried, each pair
// aligned at the top pyramid level only; the lowest-energy pair then gets the full pyramid.
struct LocalSearchOptions {
  std::vector<double> offsets_s = {0.0, -1.5, 1.5, -3.0, 3.0};  // 5 × 5 = 25 alignments
  SiftFlowOptions flow;
  bool full_pyramid = true;  // false: stop after the 25 top-level alignments (flow left empty)
  void Check() const;
};

// The frame of candidate `which` (0: image 1's survey, 1: image 2's) nearest to its time +
// offset_s; an empty Mat when there is none. All frames must have the same size.
using LocalSearchFrames = std::function<cv::Mat(int which, double offset_s)>;

struct LocalSearchPair {
  double offset1_s = 0.0;
  double offset2_s = 0.0;
  double energy = 0.0;  // top-level SIFT Flow energy
};

struct LocalSearchResult {
  std::vector<LocalSearchPair> pairs;  // every pair that had both frames
  int best = -1;                       // index into pairs
  cv::Mat image1, image2;              // the chosen frames
  SiftFlowResult flow;                 // full pyramid on the chosen pair (no consistency check)
};

// Throws rivage::Error when no pair has both frames.
LocalSearchResult LocalSearch(const LocalSearchFrames& frames, const LocalSearchOptions& options,
                              Feedback* feedback = nullptr);

}  // namespace rivage::flow
