// The engine and the project together, as `compare` uses them: one task per pair, skipped on a
// re-run when the project holds the pair with the same key.
#include <gtest/gtest.h>

#include <atomic>

#include "core/engine/engine.h"
#include "core/project/project.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "tests/support/temp_dir.h"

namespace rivage::engine {
namespace {

using project::PairRecord;
using project::Project;

constexpr int kPairs = 8;

project::SurveyRecord Survey(const std::string& id) {
  project::SurveyRecord s;
  s.id = id;
  s.root = "/data/" + id;
  return s;
}

PairRecord Pair(int64_t comparison, int k) {
  PairRecord p;
  p.comparison = comparison;
  p.index = k;
  p.a_seq = 100 + k;
  p.b_seq = 200 + 2 * k;
  p.energy = 50.0 * k;
  p.quality = static_cast<project::Quality>(k % 3);
  p.key = "pair-" + std::to_string(k) + "-options-1";
  return p;
}

// Runs the comparison's pair tasks; `stop_after` pairs stored, the run is cancelled as Ctrl-C
// would (-1: never). Returns how many pairs were computed (not skipped).
int RunComparison(Project* project, int64_t comparison, int stop_after) {
  EngineOptions options;
  options.threads = 2;
  Engine engine(options);
  std::atomic<int> computed{0};
  for (int k = 0; k < kPairs; ++k) {
    TaskSpec spec;
    spec.name = "register pair " + std::to_string(k);
    spec.key = Pair(comparison, k).key;
    spec.is_done = [=] { return project->HasPair(comparison, k, Pair(comparison, k).key); };
    spec.run = [&, k](Feedback& feedback) {
      feedback.ThrowIfCancelled();
      project->StorePair(Pair(comparison, k));
      if (++computed == stop_after) engine.CancelAll();
    };
    engine.Add(std::move(spec));
  }
  try {
    engine.WaitAll();
  } catch (const Cancelled&) {
    EXPECT_GE(stop_after, 0);
  }
  return computed.load();
}

TEST(EngineWithProject, ARerunSkipsStoredPairsAndEndsAsAnUninterruptedRun) {
  testing::TempDir dir;
  Project whole = Project::Create(dir / "whole.rivage");
  Project resumed = Project::Create(dir / "resumed.rivage");
  int64_t c_whole = 0, c_resumed = 0;
  for (Project* p : {&whole, &resumed}) {
    p->StoreSurvey(Survey("140106"));
    p->StoreSurvey(Survey("140120"));
  }
  c_whole = whole.FindOrCreateComparison("140106", "140120", "slam", "o").id;
  c_resumed = resumed.FindOrCreateComparison("140106", "140120", "slam", "o").id;

  EXPECT_EQ(RunComparison(&whole, c_whole, -1), kPairs);
  const int first = RunComparison(&resumed, c_resumed, 3);
  EXPECT_GE(first, 3);
  EXPECT_LT(first, kPairs);
  const int stored = static_cast<int>(resumed.Pairs(c_resumed).size());
  EXPECT_EQ(stored, first);
  // Run again: the same comparison, only what is missing is computed.
  EXPECT_EQ(resumed.FindOrCreateComparison("140106", "140120", "slam", "o").id, c_resumed);
  EXPECT_EQ(RunComparison(&resumed, c_resumed, -1), kPairs - stored);
  const std::vector<PairRecord> a = whole.Pairs(c_whole), b = resumed.Pairs(c_resumed);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].index, b[i].index);
    EXPECT_EQ(a[i].b_seq, b[i].b_seq);
    EXPECT_EQ(a[i].key, b[i].key);
    EXPECT_EQ(a[i].quality, b[i].quality);
  }
  EXPECT_EQ(resumed.CountQuality(c_resumed).total(), kPairs);
  // A third run computes nothing.
  EXPECT_EQ(RunComparison(&resumed, c_resumed, -1), 0);
}

}  // namespace
}  // namespace rivage::engine
