#include "core/align/appearance_align.h"

#include <cmath>
#include <cstdio>

#include "core/align/feature_cache.h"
#include "core/align/frame_sampling.h"
#include "core/align/parallel_for.h"
#include "core/align/scene_scorers.h"
#include "core/align/sequence_path.h"
#include "core/util/timer.h"

namespace rivage::align {
namespace {

// The features of the frames of one survey that `needed` marks (others stay empty), from the
// cache or computed in parallel. Frames whose image fails are dropped from `frames` (with their
// features) and counted in *missing.
std::vector<cv::Mat> SurveyFeatures(const Survey& survey, const AlignOptions& options,
                                    SceneScorer* scorer, int threads, Feedback* stage,
                                    std::vector<PlacedFrame>* frames, std::vector<bool>* needed,
                                    int* missing, AlignStats* stats) {
  const std::string method = AlignMethodName(options.method);
  FeatureCache cache(options.use_cache ? FeatureCachePath(survey.root, options.cache_dir, method,
                                                          options.FeatureKey())
                                       : std::string(),
                     options.FeatureKey());
  std::vector<cv::Mat> features(frames->size());
  std::vector<size_t> todo;
  for (size_t k = 0; k < frames->size(); ++k) {
    if (!(*needed)[k]) continue;
    if (const cv::Mat* f = cache.Find((*frames)[k].seq)) {
      features[k] = *f;
      ++stats->features_cached;
    } else {
      todo.push_back(k);
    }
  }
  std::vector<char> failed(frames->size(), 0);
  ParallelFor(todo.size(), threads, stage, "features of " + survey.id, [&](size_t t, int thread) {
    const size_t k = todo[t];
    const Frame& f = survey.frames[(*frames)[k].index];
    try {
      features[k] = scorer->Extract(survey.ImagePath(f), thread);
    } catch (const Error&) {
      failed[k] = 1;  // counted below with the frames without an image
    }
  });
  for (size_t k : todo) {
    if (failed[k]) continue;
    cache.Put((*frames)[k].seq, features[k]);
    ++stats->features_computed;
  }
  std::string error;
  if (!cache.Save(&error))
    std::fprintf(stderr, "warning: feature cache not saved: %s\n", error.c_str());
  // Drop the frames whose image failed.
  size_t kept = 0;
  for (size_t k = 0; k < frames->size(); ++k) {
    if (failed[k]) {
      ++*missing;
      continue;
    }
    (*frames)[kept] = (*frames)[k];
    features[kept] = features[k];
    (*needed)[kept] = (*needed)[k];
    ++kept;
  }
  frames->resize(kept);
  features.resize(kept);
  needed->resize(kept);
  return features;
}

}  // namespace

void AlignByAppearance(const Survey& a, const Survey& b, const AlignOptions& options,
                       Feedback* feedback, AlignResult* result) {
  AlignStats& stats = result->stats;
  std::vector<PlacedFrame> fa = SampleFrames(a, options.step_s, true, &stats.images_missing_a);
  std::vector<PlacedFrame> fb = SampleFrames(b, options.step_s, true, &stats.images_missing_b);
  if (fa.empty()) throw Error("survey " + a.id + ": no usable frame with an image to align");
  if (fb.empty()) throw Error("survey " + b.id + ": no usable frame with an image to align");
  const double window_rad = options.window_deg * M_PI / 180.0;
  // Only frames with a partner inside the window need a feature.
  std::vector<bool> need_a(fa.size(), false), need_b(fb.size(), false);
  bool any = false;
  for (size_t i = 0; i < fa.size(); ++i) {
    for (size_t j = 0; j < fb.size(); ++j) {
      if (!InWindow(fa[i], fb[j], options.window_m, window_rad)) continue;
      need_a[i] = need_b[j] = true;
      any = true;
    }
  }
  CostMatrix& m = result->matrix;
  const auto axes = [&] {
    m = CostMatrix();
    for (const PlacedFrame& f : fa) m.a_seqs.push_back(f.seq), m.a_times.push_back(f.t);
    for (const PlacedFrame& f : fb) m.b_seqs.push_back(f.seq), m.b_times.push_back(f.t);
    m.Resize(fa.size(), fb.size());
  };
  if (!any) {
    axes();
    return;  // no overlap: AlignSurveysDetailed says so
  }

  const int threads = ResolveThreadCount(options.threads);
  const std::unique_ptr<SceneScorer> scorer = MakeSceneScorer(options, threads);
  Timer timer;
  Feedback stage_a(feedback, 0.0, 0.2), stage_b(feedback, 0.2, 0.4), stage_m(feedback, 0.4, 0.95);
  std::vector<cv::Mat> feat_a = SurveyFeatures(a, options, scorer.get(), threads, &stage_a, &fa,
                                               &need_a, &stats.images_missing_a, &stats);
  std::vector<cv::Mat> feat_b = SurveyFeatures(b, options, scorer.get(), threads, &stage_b, &fb,
                                               &need_b, &stats.images_missing_b, &stats);
  scorer->Prepare(std::move(feat_a), std::move(feat_b));
  stats.features_s = timer.ElapsedSeconds();

  timer.Restart();
  axes();
  std::vector<int64_t> scored(fa.size(), 0);
  ParallelFor(fa.size(), threads, &stage_m, "cost matrix", [&](size_t i, int thread) {
    if (!need_a[i]) return;
    for (size_t j = 0; j < fb.size(); ++j) {
      if (!InWindow(fa[i], fb[j], options.window_m, window_rad)) continue;
      m.at(i, j) = static_cast<float>(scorer->Cost(i, j, thread));
      ++scored[i];
    }
  });
  for (int64_t s : scored) stats.pairs_scored += s;
  stats.matrix_s = timer.ElapsedSeconds();

  timer.Restart();
  if (feedback) feedback->ThrowIfCancelled();
  const MatrixPath path = FindBestPath(m, options.path);  // well under a second
  stats.path_s = timer.ElapsedSeconds();
  stats.path_gaps = path.gaps;
  stats.path_mean_cost = path.mean_cost;
  result->path = path.cells;
  for (const PathCell& c : RowsOfPath(path, m.values, static_cast<int>(m.cols())))
    result->alignment.matches.push_back({m.a_seqs[c.i], m.b_seqs[c.j], m.at(c.i, c.j)});
}

}  // namespace rivage::align
