// Every method end to end on small simulated surveys, scored against the simulator's truth;
// the window, the cache, missing images, SLAM missing, no overlap, a bad network.
#include "core/align/align_surveys.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/align/align_eval.h"
#include "core/align/frame_sampling.h"
#include "tests/core/align/align_test_util.h"
#include "tests/support/temp_dir.h"

namespace rivage::align {
namespace {

using align::testing::SmallSimulatedPair;

Survey Load(const std::string& dir) {
  ImportReport report;
  return LoadSurvey(dir, &report);
}

// Share of matched frames within 3 s of the simulator's truth.
double WithinThreeSeconds(const Alignment& alignment, const Survey& a, const Survey& b) {
  const Reference truth = SimulatedTruthReference(a.root, b.root);
  const MethodScore s = Summarise(CompareWithReference(alignment, truth, a, b), 3.0);
  return s.frames > 0 ? s.within_step : 0.0;
}

AlignOptions Options(AlignMethod method, const std::string& cache_dir) {
  AlignOptions o;
  o.method = method;
  o.cache_dir = cache_dir;
  o.threads = 2;
  return o;
}

class AlignSurveysTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto& pair = SmallSimulatedPair();
    a_ = new Survey(Load(pair.a_dir));
    b_ = new Survey(Load(pair.b_dir));
  }
  static void TearDownTestSuite() {
    delete a_;
    delete b_;
  }
  static Survey* a_;
  static Survey* b_;
  rivage::testing::TempDir cache_;
};
Survey* AlignSurveysTest::a_ = nullptr;
Survey* AlignSurveysTest::b_ = nullptr;

TEST_F(AlignSurveysTest, GpsMatchesMostFramesNearTheTruth) {
  const AlignResult r = AlignSurveysDetailed(*a_, *b_, Options(AlignMethod::kGps, cache_.path()));
  EXPECT_EQ(r.alignment.method, "gps");
  EXPECT_GE(r.alignment.matches.size(), 25u);
  EXPECT_GE(WithinThreeSeconds(r.alignment, *a_, *b_), 0.5);
  // Every matched cell lies in the window and is its row's minimum.
  for (const PathCell& c : r.path) {
    ASSERT_TRUE(std::isfinite(r.matrix.at(c.i, c.j)));
    for (size_t j = 0; j < r.matrix.cols(); ++j) {
      if (std::isfinite(r.matrix.at(c.i, j))) {
        EXPECT_LE(r.matrix.at(c.i, c.j), r.matrix.at(c.i, j));
      }
    }
  }
}

TEST_F(AlignSurveysTest, SlamUsesTheSlamPositionsAndRunsSlamWhenMissing) {
  rivage::testing::TempDir copy;
  // Copies of the surveys without slam/: the runner is asked for each, once.
  std::filesystem::copy(a_->root, copy / "a", std::filesystem::copy_options::recursive);
  std::filesystem::copy(b_->root, copy / "b", std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(copy / "a/slam");
  std::filesystem::remove_all(copy / "b/slam");
  const Survey a = Load(copy / "a"), b = Load(copy / "b");
  AlignOptions o = Options(AlignMethod::kSlam, cache_.path());
  try {
    AlignSurveys(a, b, o);
    FAIL() << "no error without SLAM";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no SLAM results in " + a.root + "/slam"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("rivage-cli slam"), std::string::npos) << e.what();
  }
  int runs = 0;
  o.run_slam = [&](const std::string& dir, Feedback*) {
    ++runs;
    align::testing::WriteSlamFromTruth(dir);
  };
  const Alignment al = AlignSurveys(a, b, o);
  EXPECT_EQ(runs, 2);
  EXPECT_GE(al.matches.size(), 25u);
  // True positions: nearly every match within 3 s of the truth (measured 0.94: the window's
  // 20 degrees against the truth's 30, and B searched every 0.5 s).
  EXPECT_GE(WithinThreeSeconds(al, a, b), 0.9);
}

TEST_F(AlignSurveysTest, AppearanceMethodsScoreOnlyTheWindowAndFindAMonotonePath) {
  for (AlignMethod m : {AlignMethod::kSeqSlam, AlignMethod::kSiftFlow, AlignMethod::kOrb}) {
    SCOPED_TRACE(AlignMethodName(m));
    const AlignResult r = AlignSurveysDetailed(*a_, *b_, Options(m, cache_.path()));
    EXPECT_GT(r.stats.pairs_scored, 0);
    EXPECT_LT(r.stats.pairs_scored, r.stats.pairs_total);
    EXPECT_EQ(static_cast<size_t>(r.stats.pairs_scored), r.matrix.CountFinite());
    EXPECT_GE(r.alignment.matches.size(), 20u);
    for (size_t k = 1; k < r.alignment.matches.size(); ++k) {
      EXPECT_GT(r.alignment.matches[k].a_seq, r.alignment.matches[k - 1].a_seq);
      EXPECT_GE(r.alignment.matches[k].b_seq, r.alignment.matches[k - 1].b_seq);
    }
    // The window: a finite cell only between frames within 20 m and 20 degrees.
    const std::vector<PlacedFrame> fa = SampleFrames(*a_, 3.0, true);
    const std::vector<PlacedFrame> fb = SampleFrames(*b_, 3.0, true);
    ASSERT_EQ(fa.size(), r.matrix.rows());
    ASSERT_EQ(fb.size(), r.matrix.cols());
    for (size_t i = 0; i < fa.size(); ++i)
      for (size_t j = 0; j < fb.size(); ++j)
        EXPECT_EQ(std::isfinite(r.matrix.at(i, j)), InWindow(fa[i], fb[j], 20.0, M_PI / 9));
    std::printf("%s: %zu matches, %.2f within 3 s of the truth\n", AlignMethodName(m),
                r.alignment.matches.size(), WithinThreeSeconds(r.alignment, *a_, *b_));
  }
}

TEST_F(AlignSurveysTest, SecondRunReadsEveryFeatureFromTheCache) {
  const AlignOptions o = Options(AlignMethod::kSeqSlam, cache_.path());
  const AlignResult first = AlignSurveysDetailed(*a_, *b_, o);
  EXPECT_EQ(first.stats.features_cached, 0);
  EXPECT_GT(first.stats.features_computed, 0);
  const AlignResult second = AlignSurveysDetailed(*a_, *b_, o);
  EXPECT_EQ(second.stats.features_computed, 0);
  EXPECT_EQ(second.stats.features_cached, first.stats.features_computed);
  ASSERT_EQ(second.alignment.matches.size(), first.alignment.matches.size());
  for (size_t k = 0; k < first.alignment.matches.size(); ++k) {
    EXPECT_EQ(second.alignment.matches[k].b_seq, first.alignment.matches[k].b_seq);
    EXPECT_EQ(second.alignment.matches[k].score, first.alignment.matches[k].score);
  }
  // Other options are another cache entry.
  AlignOptions other = o;
  other.seqslam_patch = 4;
  EXPECT_EQ(AlignSurveysDetailed(*a_, *b_, other).stats.features_cached, 0);
}

TEST_F(AlignSurveysTest, MissingImagesAreSkippedAndCounted) {
  Survey a = *a_;
  const std::vector<PlacedFrame> fa = SampleFrames(a, 3.0, true);
  a.frames[fa[3].index].flags |= kFlagImageMissing;  // as the importer flags a missing file
  Survey a2 = *a_;
  a2.frames[fa[5].index].image = "no/such/image.jpg";  // listed, but unreadable
  AlignOptions o = Options(AlignMethod::kSeqSlam, cache_.path());
  o.use_cache = false;  // the unreadable image must be read, not found in the cache
  for (const Survey* s : {&a, &a2}) {
    const AlignResult r = AlignSurveysDetailed(*s, *b_, o);
    EXPECT_EQ(r.stats.images_missing_a, 1);
    EXPECT_EQ(r.matrix.rows(), fa.size() - 1);
    const seq_t gone = s == &a ? fa[3].seq : fa[5].seq;
    for (const FrameMatch& m : r.alignment.matches) EXPECT_NE(m.a_seq, gone);
  }
}

TEST_F(AlignSurveysTest, SurveysFarApartDoNotOverlap) {
  Survey far = *b_;
  for (Frame& f : far.frames) f.x += 500.0;
  for (AlignMethod m : {AlignMethod::kGps, AlignMethod::kSeqSlam}) {
    try {
      AlignSurveys(*a_, far, Options(m, cache_.path()));
      FAIL() << "no NoOverlap";
    } catch (const NoOverlap& e) {
      EXPECT_NE(std::string(e.what()).find("do not overlap"), std::string::npos);
    }
  }
  Survey empty = *b_;
  empty.frames.clear();
  EXPECT_THROW(AlignSurveys(*a_, empty, Options(AlignMethod::kGps, "")), Error);
}

TEST_F(AlignSurveysTest, CnnRunsAUserNetworkAndRejectsAFileThatIsNotOne) {
  rivage::testing::TempDir dir;
  // A tiny Caffe network with no weights: average pooling to 8 x 8 cells then a ReLU.
  const std::string model = dir.Write("tiny.prototxt", R"(name: "tiny"
input: "data"
input_shape { dim: 1 dim: 3 dim: 32 dim: 32 }
layer { name: "pool1" type: "Pooling" bottom: "data" top: "pool1"
        pooling_param { pool: AVE kernel_size: 4 stride: 4 } }
layer { name: "relu1" type: "ReLU" bottom: "pool1" top: "relu1" }
)");
  AlignOptions o = Options(AlignMethod::kCnn, cache_.path());
  o.cnn_model = model;
  o.cnn_width = o.cnn_height = 32;
  o.cnn_layer = "pool1";
  const AlignResult r = AlignSurveysDetailed(*a_, *b_, o);
  EXPECT_GE(r.alignment.matches.size(), 20u);
  for (const FrameMatch& m : r.alignment.matches) {
    EXPECT_LE(m.score, 0.0);  // -cosine of non-negative descriptors
    EXPECT_GE(m.score, -1.0 - 1e-6);
  }
  o.cnn_layer = "conv9";
  try {
    AlignSurveys(*a_, *b_, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no layer 'conv9'"), std::string::npos) << e.what();
  }
  o.cnn_layer.clear();
  o.cnn_model = dir.Write("junk.onnx", "this is not a network");
  try {
    AlignSurveys(*a_, *b_, o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(o.cnn_model + ": not a network OpenCV DNN can read"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(AlignSurveysTest, PartialOverlapScoresOnlyFramesWithAPartner) {
  // B keeps its first half: A's later frames have no partner in the window, get no feature
  // (siftflow builds no descriptor for them) and stay unmatched.
  Survey half = *b_;
  half.frames.resize(half.frames.size() / 2);
  for (AlignMethod m : {AlignMethod::kSiftFlow, AlignMethod::kSeqSlam}) {
    SCOPED_TRACE(AlignMethodName(m));
    const AlignResult r = AlignSurveysDetailed(*a_, half, Options(m, cache_.path()));
    EXPECT_LT(r.stats.features_computed, static_cast<int>(r.matrix.rows() + r.matrix.cols()));
    EXPECT_GE(r.alignment.matches.size(), 8u);
    EXPECT_LT(r.alignment.matches.size(), r.matrix.rows());
    // The truth over all of B. seqslam is weak on these quarter-size images (0.31 here).
    if (m == AlignMethod::kSiftFlow) {
      EXPECT_GE(WithinThreeSeconds(r.alignment, *a_, *b_), 0.5);
    }
  }
}

TEST_F(AlignSurveysTest, CancelStopsTheMatrix) {
  Feedback feedback;
  feedback.Cancel();
  AlignOptions o = Options(AlignMethod::kSiftFlow, cache_.path());
  o.use_cache = false;
  EXPECT_THROW(AlignSurveys(*a_, *b_, o, &feedback), Cancelled);
}

}  // namespace
}  // namespace rivage::align
