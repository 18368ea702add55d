// Minimum view set speed (paper §6.1: "less than 30 seconds on a laptop"; target here:
// <= 0.1 s for 4,000 pairs on one core). Two synthetic surveys circle a round lake of
// 4,000 frames each (0.4 m apart: ~1.6 km of shore), 10 m from the shore, with GPS and
// compass noise, and SLAM shore landmarks spread over the banks.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <tuple>

#include "core/cover/view_set.h"
#include "core/geometry/symphony_pose.h"

namespace rivage::cover {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Lake {
  Survey a, b;
  slam::SlamMap slam_a, slam_b;
  align::Alignment alignment;
};

Survey Circle(const char* id, int frames, double radius, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gps(0.0, 1.0), compass(0.0, 0.03), gyro(0.0, 0.02);
  Survey s;
  s.id = id;
  s.camera = CameraModel::SymphonyAxis();
  for (int i = 0; i < frames; ++i) {
    const double phi = 2 * kPi * i / frames;
    Frame f;
    f.seq = 1000 + 10 * i;
    f.t = i;
    f.x = radius * std::cos(phi) + gps(rng);
    f.y = radius * std::sin(phi) + gps(rng);
    // Counter-clockwise: the shore (outside the circle) lies to starboard.
    f.theta = phi + kPi / 2 + compass(rng);
    f.pan = kSymphonyPanStarboard;
    f.tilt = kSymphonyTilt;
    f.omega = 2 * kPi / frames + gyro(rng);
    s.frames.push_back(f);
  }
  return s;
}

slam::SlamMap Banks(int landmarks, double shore_radius, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(0.0, 2 * kPi), back(0.0, 30.0);
  slam::SlamMap m;
  for (int i = 0; i < landmarks; ++i) {
    const double phi = angle(rng), r = shore_radius + back(rng);
    m.landmarks.push_back({i, {r * std::cos(phi), r * std::sin(phi), 1.0}, LandmarkClass::kShore});
  }
  return m;
}

const Lake& MakeLake() {
  static const Lake lake = [] {
    const int kFrames = 4000;
    const double radius = kFrames * 0.4 / (2 * kPi);
    Lake l;
    l.a = Circle("140616", kFrames, radius, 1);
    l.b = Circle("140707", kFrames, radius + 1.0, 2);
    l.slam_a = Banks(20000, radius + 10, 3);
    l.slam_b = Banks(20000, radius + 10, 4);
    // SLAM's poses: the true circles within 0.3 m and 0.5 degrees (docs/benchmarks.md, SLAM).
    for (auto [survey, slam, r, seed] :
         {std::tuple(&l.a, &l.slam_a, radius, 5u), std::tuple(&l.b, &l.slam_b, radius + 1.0, 6u)}) {
      std::mt19937 rng(seed);
      std::normal_distribution<double> pos(0.0, 0.3), yaw(0.0, 0.009);
      for (int i = 0; i < kFrames; ++i) {
        const double phi = 2 * kPi * i / kFrames;
        slam::SlamPoseRow p;
        p.seq = survey->frames[i].seq;
        p.position = {r * std::cos(phi) + pos(rng), r * std::sin(phi) + pos(rng), 0.0};
        p.yaw = phi + kPi / 2 + yaw(rng);
        slam->poses.push_back(p);
      }
    }
    for (int i = 0; i < kFrames; ++i)
      l.alignment.matches.push_back({l.a.frames[i].seq, l.b.frames[i].seq, 0.0});
    return l;
  }();
  return lake;
}

void Run(benchmark::State& state, bool slam) {
  const Lake& l = MakeLake();
  ViewSet vs;
  for (auto _ : state) {
    vs = SelectViewSet(l.a, slam ? &l.slam_a : nullptr, l.b, slam ? &l.slam_b : nullptr,
                       l.alignment, ViewSetOptions(), nullptr);
    benchmark::DoNotOptimize(vs.pairs.data());
  }
  state.counters["pairs"] = vs.candidates;
  state.counters["selected"] = static_cast<double>(vs.pairs.size());
  state.counters["coverage"] = vs.coverage;
}

void BM_ViewSet4000PairsSlamShore(benchmark::State& state) { Run(state, true); }
void BM_ViewSet4000PairsPoseShore(benchmark::State& state) { Run(state, false); }
BENCHMARK(BM_ViewSet4000PairsSlamShore)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ViewSet4000PairsPoseShore)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace rivage::cover

BENCHMARK_MAIN();
