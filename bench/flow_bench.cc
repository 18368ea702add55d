// Google Benchmark of the SIFT Flow engine against OpenCV's dense flows on the same pairs.
// Pairs: Middlebury "aloe" (opencv-doc) and two consecutive Lake Symphony frames, at 320×240
// and 704×480. Run: build/bench/flow_bench [--benchmark_filter=...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <tuple>

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/optflow.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/flow/dense_sift.h"
#include "core/flow/dual_layer_bp.h"
#include "core/flow/flow_tools.h"
#include "core/flow/local_search.h"
#include "core/flow/scene_match.h"
#include "core/flow/sift_flow.h"

namespace {

const std::string kAloe = "/usr/share/doc/opencv-doc/examples/data/";
const std::string kSymphony =
    std::string(RIVAGE_SOURCE_DIR) + "/resources/data/symphony-sample/140106/0005/";

struct Pair {
  cv::Mat a, b;
};

cv::Mat Load(const std::string& path) {
  cv::Mat m = cv::imread(path);
  if (m.empty()) {
    std::fprintf(stderr, "flow_bench: cannot read %s\n", path.c_str());
    std::exit(3);
  }
  return m;
}

// which: 0 = aloe, 1 = Symphony frames 0783/0784.
const Pair& GetPair(int which, int w, int h) {
  static std::map<std::tuple<int, int, int>, Pair> cache;
  auto key = std::make_tuple(which, w, h);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  Pair p;
  p.a = rivage::flow::ResizeArea(Load(which == 0 ? kAloe + "aloeL.jpg" : kSymphony + "0783.jpg"), w,
                                 h);
  p.b = rivage::flow::ResizeArea(Load(which == 0 ? kAloe + "aloeR.jpg" : kSymphony + "0784.jpg"), w,
                                 h);
  return cache[key] = p;
}

void SetSize(benchmark::State& state, int which) {
  state.SetLabel(std::string(which == 0 ? "aloe " : "symphony ") + std::to_string(state.range(1)) +
                 "x" + std::to_string(state.range(2)));
}

void BM_SiftFlow(benchmark::State& state) {
  const Pair& p = GetPair(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                          static_cast<int>(state.range(2)));
  rivage::flow::SiftFlowOptions o;
  o.consistency_threshold = state.range(3) ? 1.0f : 0.0f;
  double energy = 0;
  for (auto _ : state) energy = rivage::flow::ComputeSiftFlow(p.a, p.b, cv::Mat(), o).energy;
  state.counters["energy"] = energy;
  SetSize(state, static_cast<int>(state.range(0)));
}

void BM_SiftFlowOriginalSchedule(benchmark::State& state) {
  const Pair& p = GetPair(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                          static_cast<int>(state.range(2)));
  rivage::flow::SiftFlowOptions o;
  o.consistency_threshold = 0;
  o.patience = 0;  // every iteration, as the release
  double energy = 0;
  for (auto _ : state) energy = rivage::flow::ComputeSiftFlow(p.a, p.b, cv::Mat(), o).energy;
  state.counters["energy"] = energy;
  SetSize(state, static_cast<int>(state.range(0)));
}

void BM_DenseSift(benchmark::State& state) {
  const Pair& p = GetPair(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                          static_cast<int>(state.range(2)));
  for (auto _ : state)
    benchmark::DoNotOptimize(
        rivage::flow::ComputeDenseSift(p.a, rivage::flow::DenseSiftOptions()).data.data());
  SetSize(state, static_cast<int>(state.range(0)));
}

// One image's descriptor pyramid on one thread, its finest level streamed (what
// rivage-cli register makes beside the faulting in of its memory).
void BM_SiftPyramid(benchmark::State& state) {
  const Pair& p = GetPair(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                          static_cast<int>(state.range(2)));
  rivage::flow::SiftFlowOptions options;
  options.num_threads = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        rivage::flow::BuildSiftPyramid(p.a, options, /*keep_finest=*/false).levels[1].data.data());
  }
  SetSize(state, static_cast<int>(state.range(0)));
}

void BM_Dis(benchmark::State& state) {
  const Pair& p = GetPair(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                          static_cast<int>(state.range(2)));
  cv::Mat ga, gb, flow;
  cv::cvtColor(p.a, ga, cv::COLOR_BGR2GRAY);
  cv::cvtColor(p.b, gb, cv::COLOR_BGR2GRAY);
  auto dis = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
  for (auto _ : state) {
    flow = cv::Mat();  // DIS would refine the previous run's output instead of starting anew
    dis->calc(ga, gb, flow);
  }
  SetSize(state, static_cast<int>(state.range(0)));
}

void BM_Farneback(benchmark::State& state) {
  const Pair& p = GetPair(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                          static_cast<int>(state.range(2)));
  cv::Mat ga, gb, flow;
  cv::cvtColor(p.a, ga, cv::COLOR_BGR2GRAY);
  cv::cvtColor(p.b, gb, cv::COLOR_BGR2GRAY);
  for (auto _ : state) cv::calcOpticalFlowFarneback(ga, gb, flow, 0.5, 5, 15, 5, 7, 1.5, 0);
  SetSize(state, static_cast<int>(state.range(0)));
}

void BM_DeepFlow(benchmark::State& state) {
  const Pair& p = GetPair(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                          static_cast<int>(state.range(2)));
  cv::Mat ga, gb, flow;
  cv::cvtColor(p.a, ga, cv::COLOR_BGR2GRAY);
  cv::cvtColor(p.b, gb, cv::COLOR_BGR2GRAY);
  auto deep = cv::optflow::createOptFlow_DeepFlow();
  for (auto _ : state) {
    flow = cv::Mat();
    deep->calc(ga, gb, flow);
  }
  SetSize(state, static_cast<int>(state.range(0)));
}

// One §5.3 scene-matching score between two precomputed 44×30 descriptors.
void BM_SceneMatchScore(benchmark::State& state) {
  const Pair& p = GetPair(1, 704, 480);
  const rivage::flow::SceneMatchOptions o;
  const rivage::flow::SceneDescriptor a = rivage::flow::ComputeSceneDescriptor(p.a, o);
  const rivage::flow::SceneDescriptor b = rivage::flow::ComputeSceneDescriptor(p.b, o);
  double e = 0;
  rivage::flow::BpWorkspace workspace;  // as a cost-matrix loop keeps one per thread
  for (auto _ : state) e = rivage::flow::SceneMatchingEnergy(a, b, o, &workspace);
  state.counters["energy"] = e;
}

// The §6.2 local search: 5 + 5 Symphony frames, 25 top-level alignments, then the full
// pyramid on the best pair (range(3) = 0: top level only, the part the target is about).
void BM_LocalSearch(benchmark::State& state) {
  const int w = static_cast<int>(state.range(1)), h = static_cast<int>(state.range(2));
  std::vector<cv::Mat> frames;
  for (int i = 783; i <= 789; ++i)
    frames.push_back(
        rivage::flow::ResizeArea(Load(kSymphony + "0" + std::to_string(i) + ".jpg"), w, h));
  rivage::flow::LocalSearchOptions o;
  // Frames here are ~0.1 s apart: map the offsets onto neighbouring frames.
  auto source = [&](int which, double offset) {
    const int centre = which == 0 ? 2 : 4;
    return frames[std::clamp(centre + static_cast<int>(std::lround(offset / 1.5)), 0, 6)];
  };
  for (auto _ : state) {
    if (state.range(3)) {
      benchmark::DoNotOptimize(rivage::flow::LocalSearch(source, o).best);
    } else {
      // Top level only: pyramids + 25 top-level alignments, no final full pyramid.
      rivage::flow::LocalSearchOptions top = o;
      top.full_pyramid = false;
      benchmark::DoNotOptimize(rivage::flow::LocalSearch(source, top).best);
    }
  }
  state.SetLabel("symphony " + std::to_string(w) + "x" + std::to_string(h) +
                 (state.range(3) ? " +full" : " top only"));
}

void Sizes(benchmark::internal::Benchmark* b) {
  for (int which : {0, 1}) {
    b->Args({which, 320, 240, 0});
    b->Args({which, 704, 480, 0});
  }
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

BENCHMARK(BM_SiftFlow)->Apply(Sizes);
BENCHMARK(BM_SiftFlow)
    ->Args({0, 320, 240, 1})
    ->Args({1, 704, 480, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SiftFlowOriginalSchedule)
    ->Args({0, 320, 240, 0})
    ->Args({1, 704, 480, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_DenseSift)->Apply(Sizes);
BENCHMARK(BM_SiftPyramid)
    ->Args({0, 320, 240, 0})
    ->Args({0, 704, 480, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Dis)->Apply(Sizes);
BENCHMARK(BM_Farneback)->Apply(Sizes);
BENCHMARK(BM_DeepFlow)->Apply(Sizes);
BENCHMARK(BM_SceneMatchScore)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_LocalSearch)
    ->Args({1, 320, 240, 0})
    ->Args({1, 704, 480, 0})
    ->Args({1, 320, 240, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
