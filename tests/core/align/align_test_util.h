#pragma once

#include <filesystem>
#include <string>

#include "core/sim/simulator.h"
#include "core/sim/truth_io.h"
#include "core/survey/survey_loader.h"
#include "core/util/file.h"
#include "core/util/text.h"
#include "tests/core/sim/sim_test_util.h"
#include "tests/support/shared_test_data.h"

namespace rivage::align::testing {

// Two small simulated surveys three weeks apart (40 m of shore, 1 frame/s, quarter size),
// simulated once per build of the test binary (SharedTestData) and copied for each process.
struct SimPair {
  std::string a_dir, b_dir;
};

inline const SimPair& SmallSimulatedPair() {
  static const SimPair pair = [] {
    const std::string shared =
        rivage::testing::SharedTestData("small-pair-seed7", [](const std::string& dir) {
          const sim::SimulateResult r =
              sim::Simulate(dir + "/surveys", sim::testing::SmallPairOptions(40.0), nullptr);
          auto name = [](const std::string& p) {
            return std::filesystem::path(p).filename().string();
          };
          WriteTextFile(dir + "/pair.txt",
                        name(r.survey_dirs.at(0)) + "\n" + name(r.survey_dirs.at(1)) + "\n");
        });
    const std::string root = sim::testing::MakeTempDir();
    rivage::testing::CopySharedTestData(shared + "/surveys", root);
    const std::string names = ReadTextFile(shared + "/pair.txt");
    const size_t newline = names.find('\n');
    return SimPair{JoinPath(root, names.substr(0, newline)),
                   JoinPath(root, names.substr(newline + 1, names.size() - newline - 2))};
  }();
  return pair;
}

// A stand-in for rivage-cli slam's outputs: the true positions and yaws as "optimised" poses
// and no landmark, in <survey>/slam/ (SLAM itself is tested in tests/core/slam).
inline void WriteSlamFromTruth(const std::string& survey_dir) {
  std::string poses = "seq,t,x,y,z,yaw,gps_x,gps_y,observations,reproj_before_px,reproj_after_px\n";
  for (const TruthPose& p : LoadSurveyTruth(survey_dir).poses) {
    poses += StringPrintf("%lld,%.6f,%.6f,%.6f,0,%.9f,%.6f,%.6f,0,nan,nan\n",
                          static_cast<long long>(p.seq), p.t, p.boat_x, p.boat_y, p.boat_yaw,
                          p.boat_x, p.boat_y);
  }
  CreateDirectories(JoinPath(survey_dir, "slam"));
  WriteTextFile(JoinPath(survey_dir, "slam/poses.csv"), poses);
  WriteTextFile(JoinPath(survey_dir, "slam/landmarks.csv"), "id,x,y,z,class\n");
}

}  // namespace rivage::align::testing
