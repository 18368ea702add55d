#include "core/flow/local_search.h"

#include <cmath>
#include <limits>

#include "core/flow/dual_layer_bp.h"
#include "core/flow/parallel.h"
#include "core/util/error.h"
#include "core/util/feedback.h"

namespace rivage::flow {

void LocalSearchOptions::Check() const {
  RIVAGE_CHECK(!offsets_s.empty(), "local search: no time offsets");
  flow.Check();
}

LocalSearchResult LocalSearch(const LocalSearchFrames& frames, const LocalSearchOptions& options,
                              Feedback* feedback) {
  options.Check();
  RIVAGE_CHECK(static_cast<bool>(frames), "local search: no frame source");
  const int n = static_cast<int>(options.offsets_s.size());
  std::vector<cv::Mat> images[2];
  for (int which = 0; which < 2; ++which) {
    for (double offset : options.offsets_s) images[which].push_back(frames(which, offset));
  }
  cv::Size size;
  for (int which = 0; which < 2; ++which) {
    for (const cv::Mat& im : images[which]) {
      if (im.empty()) continue;
      if (size.area() == 0) size = im.size();
      RIVAGE_CHECK(im.size() == size, "local search: frames differ in size");
    }
  }
  // One thread per pyramid / pair: small top-level problems parallelise better across pairs.
  const int threads = internal::ResolveThreads(options.flow.num_threads);
  SiftFlowOptions single = options.flow;
  single.num_threads = 1;
  std::vector<SiftPyramid> pyramids(2 * n);
#pragma omp parallel for schedule(dynamic) num_threads(threads) if (threads > 1)
  for (int i = 0; i < 2 * n; ++i) {
    const cv::Mat& im = images[i / n][i % n];
    if (!im.empty()) pyramids[i] = BuildSiftPyramid(im, single);
  }
  if (feedback != nullptr) feedback->SetProgress(0.2, "local search: descriptors");
  const int top = options.flow.pyramid_levels - 1;
  std::vector<double> energy(static_cast<size_t>(n) * n, std::numeric_limits<double>::quiet_NaN());
  const Feedback cancel_only(feedback, 0.2, 0.2);
  std::vector<BpWorkspace> workspaces(threads);  // one per thread, reused across pairs
#pragma omp parallel for schedule(dynamic) num_threads(threads) if (threads > 1)
  for (int k = 0; k < n * n; ++k) {
    const SiftPyramid& a = pyramids[k / n];
    const SiftPyramid& b = pyramids[n + k % n];
    if (a.levels.empty() || b.levels.empty() || cancel_only.IsCancelled()) continue;
    BpWorkspace* ws = &workspaces[internal::ThreadIndex()];
    energy[k] = SiftFlowOnPyramids(a, b, cv::Mat(), single, top, nullptr, ws).energy;
  }
  cancel_only.ThrowIfCancelled();
  LocalSearchResult result;
  int best_k = -1;
  for (int k = 0; k < n * n; ++k) {
    if (std::isnan(energy[k])) continue;
    LocalSearchPair pair;
    pair.offset1_s = options.offsets_s[k / n];
    pair.offset2_s = options.offsets_s[k % n];
    pair.energy = energy[k];
    if (result.best < 0 || pair.energy < result.pairs[result.best].energy) {
      result.best = static_cast<int>(result.pairs.size());
      best_k = k;
    }
    result.pairs.push_back(pair);
  }
  RIVAGE_CHECK(best_k >= 0, "local search: no offset pair has frames from both surveys");
  result.image1 = images[0][best_k / n];
  result.image2 = images[1][best_k % n];
  if (!options.full_pyramid) {
    if (feedback != nullptr) feedback->SetProgress(1.0, "local search done");
    return result;
  }
  if (feedback != nullptr)
    feedback->SetProgress(0.5, "local search: full pyramid on the best pair");
  Feedback full_stage(feedback, 0.5, 1.0);
  result.flow = SiftFlowOnPyramids(pyramids[best_k / n], pyramids[n + best_k % n], cv::Mat(),
                                   options.flow, 0, &full_stage);
  if (feedback != nullptr) feedback->SetProgress(1.0, "local search done");
  return result;
}

}  // namespace rivage::flow
