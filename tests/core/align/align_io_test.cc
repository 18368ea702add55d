// Cost matrix and path files, the feature cache, and the scorers' building blocks.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "core/align/align_options.h"
#include "core/align/cost_matrix.h"
#include "core/align/feature_cache.h"
#include "core/align/scene_scorers.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "tests/support/temp_dir.h"

namespace rivage::align {
namespace {
using testing::TempDir;

CostMatrix SmallMatrix() {
  CostMatrix m;
  m.a_seqs = {10, 13, 16};
  m.b_seqs = {100, 103};
  m.Resize(3, 2);
  m.at(0, 0) = -41.5f;
  m.at(1, 1) = 0.25f;
  m.at(2, 1) = 1e6f;
  return m;
}

TEST(CostMatrixCsv, RoundTripsValuesAndWindowGaps) {
  TempDir dir;
  const CostMatrix m = SmallMatrix();
  WriteCostMatrixCsv(dir / "matrix.csv", m);
  EXPECT_EQ(ReadTextFile(dir / "matrix.csv"),
            "a_seq\\b_seq,100,103\n10,-41.5,\n13,,0.25\n16,,1000000\n");
  const CostMatrix r = ReadCostMatrixCsv(dir / "matrix.csv");
  EXPECT_EQ(r.a_seqs, m.a_seqs);
  EXPECT_EQ(r.b_seqs, m.b_seqs);
  for (size_t k = 0; k < m.values.size(); ++k) {
    if (std::isnan(m.values[k])) {
      EXPECT_TRUE(std::isnan(r.values[k]));
    } else {
      EXPECT_EQ(r.values[k], m.values[k]);
    }
  }
  WritePathCsv(dir / "path.csv", m, {{0, 0}, {1, 1}, {2, 1}});
  const std::vector<PathCell> p = ReadPathCsv(dir / "path.csv", m);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[2].i, 2);
  EXPECT_EQ(p[2].j, 1);
}

TEST(CostMatrixCsv, NamesTheLineOfAMalformedRow) {
  TempDir dir;
  const std::string path = dir.Write("m.csv", "a_seq\\b_seq,1,2\n5,0.5,\n6,abc,1\n");
  try {
    ReadCostMatrixCsv(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ":3: not a number: 'abc'");
  }
  const std::string short_row = dir.Write("s.csv", "a_seq\\b_seq,1,2\n5,0.5\n");
  EXPECT_THROW(ReadCostMatrixCsv(short_row), Error);
  const std::string p = dir.Write("p.csv", "a_seq,b_seq,cost\n10,999,\n");
  try {
    ReadPathCsv(p, SmallMatrix());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), p + ":2: seq not in the cost matrix");
  }
}

TEST(FeatureCache, RoundTripsAndIgnoresAnotherKeyOrATruncatedFile) {
  TempDir dir;
  const std::string path = FeatureCachePath("/some/survey", dir.path(), "orb", "orb-n500");
  EXPECT_NE(path, FeatureCachePath("/other/survey", dir.path(), "orb", "orb-n500"));
  EXPECT_EQ(FeatureCachePath("/s", "", "orb", "k").rfind("/s/cache/align/orb-", 0), 0u);
  cv::Mat f(3, 32, CV_8U);
  cv::randu(f, 0, 255);
  cv::Mat g(1, 5, CV_32F, cv::Scalar(0.5f));
  {
    FeatureCache cache(path, "orb-n500");
    cache.Put(7, f);
    cache.Put(-2, g);
    cache.Put(9, cv::Mat(0, 32, CV_8U));  // an image without features
    ASSERT_TRUE(cache.Save(nullptr));
  }
  FeatureCache again(path, "orb-n500");
  ASSERT_EQ(again.size(), 3u);
  ASSERT_NE(again.Find(7), nullptr);
  EXPECT_EQ(cv::norm(*again.Find(7), f, cv::NORM_INF), 0.0);
  EXPECT_EQ(again.Find(-2)->type(), CV_32F);
  EXPECT_EQ(again.Find(9)->rows, 0);
  EXPECT_EQ(again.Find(8), nullptr);
  EXPECT_EQ(FeatureCache(path, "orb-n1000").size(), 0u);
  const std::string bytes = ReadTextFile(path);
  WriteTextFile(path, bytes.substr(0, bytes.size() - 10));
  EXPECT_EQ(FeatureCache(path, "orb-n500").size(), 0u);
  FeatureCache off("", "orb-n500");
  off.Put(1, f);
  EXPECT_EQ(off.Find(1), nullptr);
}

TEST(SceneScorers, CrossCheckedMatchesCountMutualNearestWithinTheDistance) {
  cv::Mat a(4, 32, CV_8U, cv::Scalar(0)), b(3, 32, CV_8U, cv::Scalar(0));
  a.row(1).setTo(0xff);        // 256 bits from a zero row
  b.row(0).setTo(0xff);        // matches a.row(1) exactly
  b.at<uint8_t>(1, 0) = 0x0f;  // 4 bits from a.row(0), a.row(2), a.row(3)
  b.row(2).setTo(0xf0);        // 128 bits from both kinds
  // a0/a2/a3 -> b1 (4 bits), but b1 -> a0 only: one cross-checked; a1 <-> b0: another.
  EXPECT_EQ(CountCrossCheckedMatches(a, b, 64), 2);
  EXPECT_EQ(CountCrossCheckedMatches(a, b, 3), 1);  // only the exact pair
  EXPECT_EQ(CountCrossCheckedMatches(a, cv::Mat(), 64), 0);
}

TEST(SceneScorers, PatchNormaliseGivesZeroMeanUnitDeviationPerPatch) {
  cv::Mat img(8, 16, CV_32F);
  cv::randu(img, 0, 255);
  img(cv::Rect(8, 0, 8, 8)).setTo(42);  // a flat patch
  const cv::Mat n = PatchNormalise(img, 8);
  cv::Scalar mean, dev;
  cv::meanStdDev(n(cv::Rect(0, 0, 8, 8)), mean, dev);
  EXPECT_NEAR(mean[0], 0.0, 1e-5);
  EXPECT_NEAR(dev[0], 1.0, 1e-4);
  EXPECT_EQ(cv::countNonZero(n(cv::Rect(8, 0, 8, 8))), 0);
}

TEST(AlignOptions, ChecksNameTheOption) {
  AlignOptions o;
  o.method = AlignMethod::kCnn;
  try {
    o.Check();
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "--method cnn needs --model FILE (an ONNX or Caffe network)");
  }
  EXPECT_EQ(*ParseAlignMethod("siftflow"), AlignMethod::kSiftFlow);
  EXPECT_FALSE(ParseAlignMethod("sift").has_value());
}

}  // namespace
}  // namespace rivage::align
