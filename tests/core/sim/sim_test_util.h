#pragma once

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry/symphony_pose.h"
#include "core/sim/simulator.h"
#include "core/sim/world.h"
#include "core/survey/survey.h"

namespace rivage::sim::testing {

// One world for a test binary (building it takes a fraction of a second).
inline const World& TestWorld() {
  static const World world([] {
    WorldOptions o;
    o.seed = 7;
    o.change_days = ChangeDays({{2014, 6, 16}, {2014, 7, 7}});
    return o;
  }());
  return world;
}

// The tiny preset's two surveys three weeks apart along `length_m` of shore, 1 frame/s, quarter
// size, seed 7 (the align and compare tests' pairs).
inline SimulateOptions SmallPairOptions(double length_m) {
  SimulateOptions o;
  o.preset = "tiny";
  o.seed = 7;
  o.tiny_length = length_m;
  o.fps = 1.0;
  o.scale = 0.25;
  return o;
}

inline long Day(int y, int m, int d) { return Date{y, m, d}.DaysSinceEpoch(); }

// The camera pose of a boat on the main loop at arc length s, looking at the shore.
inline Rigid3d ShorePose(const World& world, double s, double lateral = 0.0) {
  const Eigen::Vector2d t = world.main_loop().TangentAt(s);
  const Eigen::Vector2d p = world.main_loop().At(s) + Eigen::Vector2d(-t.y(), t.x()) * lateral;
  return SymphonyWorldFromCamera(p.x(), p.y(), std::atan2(t.y(), t.x()), kSymphonyPanStarboard,
                                 kSymphonyTilt);
}

// A fresh folder under /tmp, removed with everything in it when the test binary exits.
inline std::string MakeTempDir() {
  struct Cleanup {
    std::vector<std::string> dirs;
    ~Cleanup() {
      for (const std::string& d : dirs) std::filesystem::remove_all(d);
    }
  };
  static Cleanup cleanup;
  char pattern[] = "/tmp/rivage-sim-test.XXXXXX";
  const char* dir = ::mkdtemp(pattern);
  if (!dir) return "";
  cleanup.dirs.push_back(dir);
  return dir;
}

}  // namespace rivage::sim::testing
