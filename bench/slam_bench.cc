// SLAM back-end cost against survey length: the factor graph of a synthetic survey (known
// truth, the paper's sensor noise, tracks without images) solved in windows then globally.
// Time and memory should grow linearly with the number of frames.
#include <cstdio>

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/slam/feature_tracker.h"
#include "core/slam/survey_slam.h"
#include "core/slam/synthetic_survey.h"
#include "core/slam/truth_metrics.h"

namespace rivage {
namespace {

void BM_OptimiseSlam(benchmark::State& state) {
  slam::synthetic::SyntheticSurveyOptions scene;
  scene.frames = static_cast<int>(state.range(0));
  scene.points = scene.frames * 10;  // ~25 points per metre of shore at 0.4 m/s
  const slam::synthetic::SyntheticSurvey survey = slam::synthetic::MakeSyntheticSurvey(scene);
  slam::SlamOptions options;
  options.num_threads = 2;
  slam::SlamResult result;
  for (auto _ : state) {
    result = slam::OptimiseSlam(survey.camera, survey.frames, survey.tracks, options, nullptr);
  }
  const slam::TruthMetrics truth = slam::EvaluateAgainstTruth(result, survey.truth);
  for (const slam::SlamResult::Solve& solve : result.solves) {
    std::fprintf(stderr,
                 "  solve frames [%d, %d): %d iterations, %d landmarks, %d observations, %.2f s\n",
                 solve.first_frame, solve.last_frame, solve.iterations, solve.landmarks,
                 solve.observations, solve.seconds);
  }
  std::fprintf(
      stderr,
      "  reprojection %.2f -> %.3f px, position RMSE %.3f m (GPS %.3f m), heading RMSE %.3f deg\n",
      result.reproj_before_px, result.reproj_after_px, truth.position_rmse_m, truth.gps_rmse_m,
      truth.heading_rmse_deg);
  state.counters["frames"] = scene.frames;
  state.counters["observations"] = result.observations;
  state.counters["windows"] = result.windows;
  state.counters["reproj_after_px"] = result.reproj_after_px;
  state.counters["position_rmse_m"] = truth.position_rmse_m;
  state.counters["gps_rmse_m"] = truth.gps_rmse_m;
  state.counters["heading_rmse_deg"] = truth.heading_rmse_deg;
  // frames / 1000 per second, inverted: milliseconds per frame (it once counted seconds).
  state.counters["ms_per_frame"] =
      benchmark::Counter(scene.frames * 1e-3, benchmark::Counter::kIsIterationInvariantRate |
                                                  benchmark::Counter::kInvert);
}
BENCHMARK(BM_OptimiseSlam)
    ->Arg(150)
    ->Arg(250)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

// The front end per image: Harris detection in empty cells plus forward-backward KLT, on
// full-size 704x480 views sliding over a blurred random texture (3 px per frame).
void BM_TrackFeatures(benchmark::State& state) {
  const int frames = 50;
  cv::Mat noise(480 + 60, 704 + 3 * frames, CV_8UC1);
  cv::RNG rng(5);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::Mat texture;
  cv::GaussianBlur(noise, texture, cv::Size(0, 0), 2.0);
  std::vector<cv::Mat> views;
  for (int i = 0; i < frames; ++i)
    views.push_back(texture(cv::Rect(3 * (frames - i), 30, 704, 480)).clone());
  size_t tracks = 0;
  for (auto _ : state) {
    slam::FeatureTracker tracker{slam::TrackerOptions()};
    for (int i = 0; i < frames; ++i) tracker.AddImage(i, views[i], false);
    tracks = tracker.Finish().size();
  }
  state.counters["tracks"] = static_cast<double>(tracks);
  state.counters["ms_per_image"] = benchmark::Counter(
      frames / 1000.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_TrackFeatures)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace rivage

BENCHMARK_MAIN();
