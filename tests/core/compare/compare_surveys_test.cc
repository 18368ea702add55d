#include "core/compare/compare_surveys.h"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "core/align/cost_matrix.h"
#include "core/compare/pair_files.h"
#include "core/engine/engine.h"
#include "core/project/project.h"
#include "core/project/survey_import.h"
#include "core/sim/simulator.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "tests/core/sim/sim_test_util.h"
#include "tests/support/shared_test_data.h"
#include "tests/support/temp_dir.h"

namespace rivage::compare {
namespace {

// A stored pair is reused only under the same registration model: each model switch of SIFT
// Flow changes the comparison's key (a pair registered with the zero start must not be
// reused once multigrid is the default, nor the reverse).
TEST(CompareKeys, EverySiftFlowModelChoiceChangesTheComparisonKey) {
  const CompareOptions base;
  const std::string key = ComparisonKey(base);
  EXPECT_EQ(ComparisonKey(base), key);
  const auto changed = [&](auto edit) {
    CompareOptions o = base;
    edit(o.registration.flow);
    return ComparisonKey(o) != key;
  };
  EXPECT_TRUE(changed([](flow::SiftFlowOptions& f) { f.multigrid = !f.multigrid; }));
  EXPECT_TRUE(changed([](flow::SiftFlowOptions& f) { f.consistency_level += 1; }));
  EXPECT_TRUE(changed([](flow::SiftFlowOptions& f) { f.top_grids += 1; }));
  EXPECT_TRUE(changed([](flow::SiftFlowOptions& f) { f.grid_iterations += 1; }));
  EXPECT_TRUE(changed([](flow::SiftFlowOptions& f) { f.UseReleaseModel(); }));
  // Pairs stored under the default before 2026-12-23 (Lowe's descriptor, decimating pyramid,
  // four levels) are redone under the combined model, and each of its three parts alone
  // changes the key too.
  EXPECT_TRUE(changed([](flow::SiftFlowOptions& f) { f.UsePreviousDefaultModel(); }));
  EXPECT_TRUE(
      changed([](flow::SiftFlowOptions& f) { f.sift.descriptor = flow::SiftDescriptor::kLowe; }));
  EXPECT_TRUE(
      changed([](flow::SiftFlowOptions& f) { f.pyramid = flow::SiftPyramidModel::kDecimate; }));
  EXPECT_TRUE(changed([](flow::SiftFlowOptions& f) { f.pyramid_levels = 4; }));
  EXPECT_TRUE(changed([](flow::SiftFlowOptions& f) { f.sift.norm_floor *= 2; }));
  EXPECT_TRUE(changed([](flow::SiftFlowOptions& f) { f.sift.blur_size += 2; }));
  EXPECT_FALSE(changed([](flow::SiftFlowOptions& f) { f.num_threads = 7; }));  // not a result
  // The local search's model is in the key too.
  CompareOptions previous_search = base;
  previous_search.registration.local_search.flow.UsePreviousDefaultModel();
  EXPECT_NE(ComparisonKey(previous_search), key);
}

// Two small simulated surveys three weeks apart (24 m of shore, 1 frame/s, 176 x 120: shorter
// than align_test_util.h's 40 m, so the three comparisons of a test stay quick), made
// once per build of the test binary (SharedTestData); GPS alignment (no SLAM here: core tests do
// not run Ceres).
class CompareSurveysTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new testing::TempDir();
    const std::string shared =
        testing::SharedTestData("compare-pair-seed7", [](const std::string& dir) {
          sim::Simulate(dir + "/surveys", sim::testing::SmallPairOptions(24.0), nullptr);
        });
    testing::CopySharedTestData(shared + "/surveys", *dir_ / "surveys");
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  static project::Project NewProject(const std::string& name) {
    project::Project p = project::Project::Create(*dir_ / name);
    const project::ImportOutcome out = project::ImportSurveys(&p, {*dir_ / "surveys"});
    EXPECT_EQ(out.imported.size(), 2u);
    return p;
  }
  static CompareOptions Options() {
    CompareOptions o;
    o.align.method = align::AlignMethod::kGps;
    o.align.use_cache = false;
    o.registration.local_search.flow.pyramid_levels = 3;
    o.registration.flow.pyramid_levels = 3;
    o.jobs = 2;
    return o;
  }
  static testing::TempDir* dir_;
};
testing::TempDir* CompareSurveysTest::dir_ = nullptr;

TEST_F(CompareSurveysTest, StoresEveryPairAndARerunReusesThem) {
  project::Project p = NewProject("a.rivage");
  engine::Engine engine;
  const CompareSummary s = CompareSurveys(p, engine, "140616", "140707", Options());
  EXPECT_EQ(s.method, "gps");
  EXPECT_GE(s.selected, 2);
  EXPECT_LT(s.selected, s.candidates);
  EXPECT_EQ(s.registered, s.selected);
  EXPECT_EQ(s.reused, 0);
  EXPECT_TRUE(s.failures.empty());
  EXPECT_EQ(s.quality.total(), s.registered);
  const std::vector<project::PairRecord> pairs = p.Pairs(s.comparison);
  ASSERT_EQ(static_cast<int>(pairs.size()), s.selected);
  for (const project::PairRecord& r : pairs) {
    EXPECT_TRUE(std::filesystem::exists(p.CachePath(r.flow))) << r.flow;
    EXPECT_TRUE(std::filesystem::exists(p.CachePath(r.warp))) << r.warp;
  }
  const project::ComparisonRecord c = *p.FindComparison(s.comparison);
  EXPECT_EQ(c.status, project::ComparisonStatus::kDone);
  // The coarse alignment's cost matrix and path, for the workstation: its path is the stored
  // matches, each on a finite cell of the matrix.
  const std::string files = p.CachePath(AlignmentFilesDir(c.alignment));
  const align::CostMatrix m = align::ReadCostMatrixCsv(files + "/" + kAlignmentMatrixFile);
  const std::vector<align::PathCell> path = align::ReadPathCsv(files + "/" + kAlignmentPathFile, m);
  const std::vector<align::FrameMatch> matches = p.FindAlignment(c.alignment)->matches;
  ASSERT_EQ(path.size(), matches.size());
  for (size_t k = 0; k < path.size(); ++k) {
    EXPECT_EQ(m.a_seqs[path[k].i], matches[k].a_seq);
    EXPECT_EQ(m.b_seqs[path[k].j], matches[k].b_seq);
    EXPECT_TRUE(std::isfinite(m.at(path[k].i, path[k].j)));
  }
  EXPECT_GT(m.CountFinite(), path.size());  // the whole window, not only the path
  // A project stored before the matrix was kept: a re-run writes it (gps redoes it at once).
  std::filesystem::remove_all(files);
  // Same options again: the same comparison, nothing redone.
  const CompareSummary again = CompareSurveys(p, engine, "140616", "140707", Options());
  EXPECT_TRUE(std::filesystem::exists(files + "/" + kAlignmentMatrixFile));
  EXPECT_EQ(again.comparison, s.comparison);
  EXPECT_EQ(again.reused, s.selected);
  EXPECT_EQ(again.registered, s.registered);
  EXPECT_EQ(again.quality.precise, s.quality.precise);
}

// A comparison stored under the previous default model (Lowe's descriptor, decimating
// pyramid; what a project made before 2026-12-23 holds) is not reused under the combined
// model: its pairs are registered again, into a comparison of their own.
TEST_F(CompareSurveysTest, PairsOfThePreviousDefaultModelAreRegisteredAgain) {
  project::Project p = NewProject("previous.rivage");
  engine::Engine engine;
  CompareOptions previous = Options();
  for (flow::SiftFlowOptions* f :
       {&previous.registration.flow, &previous.registration.local_search.flow}) {
    f->sift.descriptor = flow::SiftDescriptor::kLowe;
    f->pyramid = flow::SiftPyramidModel::kDecimate;
  }
  const CompareSummary old = CompareSurveys(p, engine, "140616", "140707", previous);
  EXPECT_EQ(old.reused, 0);
  ASSERT_GE(old.registered, 2);
  const CompareSummary now = CompareSurveys(p, engine, "140616", "140707", Options());
  EXPECT_NE(now.comparison, old.comparison);
  EXPECT_EQ(now.reused, 0);
  EXPECT_EQ(now.registered, now.selected);
  EXPECT_EQ(now.selected, old.selected);  // the same view set (it does not depend on the flow)
  // The energies are in the new descriptor's units: the stored pairs are not the old ones.
  const std::vector<project::PairRecord> a = p.Pairs(old.comparison), b = p.Pairs(now.comparison);
  ASSERT_EQ(a.size(), b.size());
  int differ = 0;
  for (size_t k = 0; k < a.size(); ++k) differ += a[k].energy != b[k].energy;
  EXPECT_GT(differ, 0);
  // And the previous model once more: its stored pairs are reused, nothing is redone.
  const CompareSummary again = CompareSurveys(p, engine, "140616", "140707", previous);
  EXPECT_EQ(again.comparison, old.comparison);
  EXPECT_EQ(again.reused, old.selected);
}

TEST_F(CompareSurveysTest, CancelledMidRunThenResumedEndsWithTheSameResult) {
  project::Project full = NewProject("full.rivage");
  engine::Engine engine;
  const CompareSummary reference = CompareSurveys(full, engine, "140616", "140707", Options());

  project::Project p = NewProject("cut.rivage");
  Feedback feedback;
  std::atomic<bool> stop{false};
  // Cancel as soon as a first pair is stored, as Ctrl-C would.
  std::thread watcher([&] {
    while (!stop && p.Counts().pairs < 1) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    feedback.Cancel();
  });
  EXPECT_THROW(CompareSurveys(p, engine, "140616", "140707", Options(), &feedback), Cancelled);
  stop = true;
  watcher.join();
  const int stored = p.Counts().pairs;
  EXPECT_GE(stored, 1);
  EXPECT_LT(stored, reference.selected);
  const std::vector<project::ComparisonRecord> cs = p.Comparisons("140616", "140707");
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_EQ(cs[0].status, project::ComparisonStatus::kCancelled);

  const CompareSummary resumed = CompareSurveys(p, engine, "140616", "140707", Options());
  EXPECT_EQ(resumed.reused, stored);
  EXPECT_EQ(resumed.registered, reference.registered);
  const std::vector<project::PairRecord> a = full.Pairs(reference.comparison);
  const std::vector<project::PairRecord> b = p.Pairs(resumed.comparison);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].a_seq, b[k].a_seq);
    EXPECT_EQ(a[k].b_seq, b[k].b_seq);
    EXPECT_EQ(a[k].quality, b[k].quality);
    EXPECT_DOUBLE_EQ(a[k].energy, b[k].energy);
  }
}

TEST_F(CompareSurveysTest, UnknownSurveyIsNamed) {
  project::Project p = NewProject("u.rivage");
  engine::Engine engine;
  try {
    CompareSurveys(p, engine, "140616", "991231", Options());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              p.path() + ": no survey 991231 in the project (rivage-cli project create/add)");
  }
}

}  // namespace
}  // namespace rivage::compare
