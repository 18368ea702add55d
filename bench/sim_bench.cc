// Rendering speed of the simulated lakeshore (docs/benchmarks.md): frames per second at full
// (704 x 480) and half (352 x 240) size on the tiny preset's stretch, with both cores, and
// the cost of shadows and reflections against a bare baseline in the same run.
#include <benchmark/benchmark.h>

#include "core/geometry/symphony_pose.h"
#include "core/sim/renderer.h"
#include "core/sim/season.h"
#include "core/sim/world.h"
#include "core/survey/survey.h"

namespace {

using rivage::sim::World;

const World& TheWorld() {
  static const World world([] {
    rivage::sim::WorldOptions o;
    o.seed = 7;
    return o;
  }());
  return world;
}

void RenderBench(benchmark::State& state, double scale, bool shadows, bool reflections,
                 int threads) {
  const World& world = TheWorld();
  const auto app =
      rivage::sim::MakeAppearance(7, rivage::Date{2014, 6, 16}.DaysSinceEpoch(), 11.0, 0.1);
  const rivage::sim::CameraRays rays(rivage::CameraModel::SymphonyAxis().Scaled(scale));
  rivage::sim::RenderOptions options;
  options.shadows = shadows;
  options.reflections = reflections;
  options.threads = threads;
  rivage::sim::RenderedFrame frame;
  int k = 0;
  for (auto _ : state) {
    // March along the tiny stretch so the scene content varies as in a survey.
    const double s = world.tiny_start() + 4.0 * (k++ % 25);
    const Eigen::Vector2d p = world.main_loop().At(s), t = world.main_loop().TangentAt(s);
    const auto pose =
        rivage::SymphonyWorldFromCamera(p.x(), p.y(), std::atan2(t.y(), t.x()),
                                        rivage::kSymphonyPanStarboard, rivage::kSymphonyTilt);
    rivage::sim::RenderFrame(world, app, rays, pose, k * 1.0, options, &frame);
    benchmark::DoNotOptimize(frame.image.data);
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderFull(benchmark::State& s) { RenderBench(s, 1.0, true, true, 2); }
void BM_RenderHalf(benchmark::State& s) { RenderBench(s, 0.5, true, true, 2); }
void BM_RenderHalfOneThread(benchmark::State& s) { RenderBench(s, 0.5, true, true, 1); }
void BM_RenderFullOneThread(benchmark::State& s) { RenderBench(s, 1.0, true, true, 1); }
// Baselines in one thread (CPU time is then the frame's cost even when the machine is busy).
void BM_RenderHalfOneThreadNoShadows(benchmark::State& s) { RenderBench(s, 0.5, false, true, 1); }
void BM_RenderHalfOneThreadBaseline(benchmark::State& s) { RenderBench(s, 0.5, false, false, 1); }

void BM_BuildWorld(benchmark::State& state) {
  for (auto _ : state) {
    rivage::sim::WorldOptions o;
    o.seed = 7 + state.iterations();
    World world(o);
    benchmark::DoNotOptimize(world.primitives().data());
  }
}

BENCHMARK(BM_RenderFull)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_RenderHalf)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_RenderHalfOneThread)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_RenderFullOneThread)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_RenderHalfOneThreadNoShadows)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK(BM_RenderHalfOneThreadBaseline)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK(BM_BuildWorld)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
