#pragma once

#include <string>
#include <vector>

#include "core/align/align_options.h"
#include "core/align/alignment.h"
#include "core/align/cost_matrix.h"
#include "core/survey/survey.h"
#include "core/util/error.h"
#include "core/util/feedback.h"

namespace rivage::align {

// Thrown when two surveys share no place (no pair within the window): the alignment is done,
// and empty. rivage-cli exits 1 on it.
class NoOverlap : public Error {
 public:
  explicit NoOverlap(const std::string& message) : Error(message) {}
};

struct AlignStats {
  int frames_a = 0;          // rows of the matrix: A's frames considered
  int frames_b = 0;          // columns
  int64_t pairs_total = 0;   // rows x columns
  int64_t pairs_scored = 0;  // pairs inside the window, scored
  int images_missing_a = 0;  // sampled frames skipped: no image, or an image that failed to load
  int images_missing_b = 0;
  int features_cached = 0;  // features read from the cache / computed now
  int features_computed = 0;
  int path_gaps = 0;  // window gaps the path crosses
  double path_mean_cost = 0.0;
  double features_s = 0.0;
  double matrix_s = 0.0;
  double path_s = 0.0;
  double time_s = 0.0;
};

struct AlignResult {
  Alignment alignment;
  // Pose methods: distances d (metres); appearance methods: the method's cost. NaN outside
  // the window. The path: the matched cells in order (pose methods: each row's argmin).
  CostMatrix matrix;
  std::vector<PathCell> path;
  AlignStats stats;
};

// Coarse alignment of survey B onto survey A by options.method (paper §5): for each frame of
// A (subsampled to options.step_s) the frame of B that shows the same place. Throws NoOverlap
// when no pair is inside the window, rivage::Error on unusable input (no usable frame, SLAM
// missing without options.run_slam, a model that is not a network, ...), Cancelled.
AlignResult AlignSurveysDetailed(const Survey& a, const Survey& b, const AlignOptions& options,
                                 Feedback* feedback = nullptr);
inline Alignment AlignSurveys(const Survey& a, const Survey& b, const AlignOptions& options,
                              Feedback* feedback = nullptr) {
  return AlignSurveysDetailed(a, b, options, feedback).alignment;
}

}  // namespace rivage::align
