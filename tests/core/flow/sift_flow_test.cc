#include "core/flow/sift_flow.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/flow/dual_layer_bp.h"
#include "core/flow/flow_eval.h"
#include "core/flow/flow_tools.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "tests/core/flow/test_images.h"

namespace rivage {
namespace {

rivage::flow::SiftFlowOptions SmallOptions() {
  rivage::flow::SiftFlowOptions o;
  o.pyramid_levels = 3;
  return o;
}

// Fraction of pixels at least `margin` from the border whose flow is (u, v) exactly.
double ShareWithFlow(const cv::Mat& flow, float u, float v, int margin) {
  int good = 0, total = 0;
  for (int y = margin; y < flow.rows - margin; ++y) {
    for (int x = margin; x < flow.cols - margin; ++x) {
      const cv::Vec2f f = flow.at<cv::Vec2f>(y, x);
      good += f[0] == u && f[1] == v;
      ++total;
    }
  }
  return static_cast<double>(good) / total;
}

TEST(SiftFlow, RecoversATranslation) {
  const cv::Mat big = testing::Texture(140, 110, 7);
  const cv::Mat a = testing::Crop(big, 20, 20, 96, 72);
  const cv::Mat b = testing::Crop(big, 14, 23, 96, 72);  // a(p) = b(p + (6, −3))
  const rivage::flow::SiftFlowResult r =
      rivage::flow::ComputeSiftFlow(a, b, cv::Mat(), SmallOptions());
  ASSERT_EQ(r.flow.size(), a.size());
  EXPECT_GT(ShareWithFlow(r.flow, 6, -3, 8), 0.97);
  EXPECT_GT(r.consistent_fraction, 0.95);
  EXPECT_EQ(r.levels.size(), 3u);
  EXPECT_NEAR(r.normalized_energy, r.energy / (96.0 * 72.0), 1e-9);
  // The warped image reproduces a where the match is inside b.
  const cv::Mat warped = rivage::flow::WarpByFlow(b, r.flow);
  cv::Mat diff;
  cv::absdiff(warped(cv::Rect(8, 8, 80, 56)), a(cv::Rect(8, 8, 80, 56)), diff);
  EXPECT_LT(cv::mean(diff)[0], 2.0);
}

// The check's backward flow at half resolution (the default, consistency_level 1) against the
// full-resolution one: on a smooth warp both find the same consistent pixels, the half-size one
// to within a few percent of them.
TEST(SiftFlow, HalfResolutionBackwardFlowKeepsTheCheck) {
  const cv::Mat a = testing::Texture(112, 84, 8, 2.0);
  const cv::Mat m = cv::getRotationMatrix2D(cv::Point2f(56, 42), 2.0, 1.04);
  cv::Mat b;
  cv::warpAffine(a, b, m, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  rivage::flow::SiftFlowOptions full = SmallOptions();
  full.consistency_level = 0;
  const rivage::flow::SiftFlowResult r0 = rivage::flow::ComputeSiftFlow(a, b, cv::Mat(), full);
  const rivage::flow::SiftFlowResult r1 =
      rivage::flow::ComputeSiftFlow(a, b, cv::Mat(), SmallOptions());
  EXPECT_EQ(cv::norm(r0.flow, r1.flow, cv::NORM_INF), 0.0);  // the forward flow is the same
  EXPECT_GT(r0.consistent_fraction, 0.9);
  EXPECT_GT(r1.consistent_fraction, 0.9);
  EXPECT_NEAR(r1.consistent_fraction, r0.consistent_fraction, 0.05);
  rivage::flow::SiftFlowOptions bad = SmallOptions();
  bad.consistency_level = -1;
  EXPECT_THROW(rivage::flow::ComputeSiftFlow(a, b, cv::Mat(), bad), Error);
}

TEST(SiftFlow, RecoversASmoothWarp) {
  // b = a zoomed by 4 % and rotated 2° about the centre: true flow varies per pixel.
  const cv::Mat a = testing::Texture(112, 84, 8, 2.0);
  const cv::Point2f c(56, 42);
  const cv::Mat m = cv::getRotationMatrix2D(c, 2.0, 1.04);  // maps a's pixels to b's
  cv::Mat b;
  cv::warpAffine(a, b, m, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  cv::Mat truth(a.size(), CV_32FC2);
  for (int y = 0; y < a.rows; ++y) {
    for (int x = 0; x < a.cols; ++x) {
      const double bx = m.at<double>(0, 0) * x + m.at<double>(0, 1) * y + m.at<double>(0, 2);
      const double by = m.at<double>(1, 0) * x + m.at<double>(1, 1) * y + m.at<double>(1, 2);
      truth.at<cv::Vec2f>(y, x) = cv::Vec2f(static_cast<float>(bx - x), static_cast<float>(by - y));
    }
  }
  cv::Mat inner = cv::Mat::zeros(a.size(), CV_8U);
  inner(cv::Rect(10, 10, a.cols - 20, a.rows - 20)).setTo(255);
  const rivage::flow::SiftFlowResult r =
      rivage::flow::ComputeSiftFlow(a, b, cv::Mat(), SmallOptions());
  const rivage::flow::FlowErrorStats s = rivage::flow::EvaluateAgainstFlow(r.flow, truth, inner);
  EXPECT_LT(s.median_epe, 0.8);
  EXPECT_GT(s.within_1px, 0.85);
}

TEST(SiftFlow, EnergyNoWorseThanNaiveReference) {
  // The naive reference: per-pixel best match in the same top-level window (winner-take-all)
  // scored with the same energy. BP must not lose to it.
  const cv::Mat big = testing::Texture(80, 60, 9);
  const cv::Mat a = testing::Crop(big, 10, 10, 40, 30);
  cv::Mat b = testing::Crop(big, 13, 8, 40, 30);
  cv::Mat noise(b.size(), CV_8U);
  cv::randu(noise, 0, 40);
  b = b + noise;  // make the data term ambiguous in places
  rivage::flow::SiftFlowOptions o;
  o.pyramid_levels = 1;
  o.consistency_threshold = 0;
  const rivage::flow::SiftPyramid pa = rivage::flow::BuildSiftPyramid(a, o),
                                  pb = rivage::flow::BuildSiftPyramid(b, o);
  const rivage::flow::SiftFlowResult r =
      rivage::flow::SiftFlowOnPyramids(pa, pb, cv::Mat(), o, 0, nullptr);
  cv::Mat naive(a.size(), CV_32FC2);
  for (int y = 0; y < a.rows; ++y) {
    for (int x = 0; x < a.cols; ++x) {
      int best = 1 << 30;
      cv::Vec2f bf(0, 0);
      for (int v = -o.top_radius; v <= o.top_radius; ++v) {
        for (int u = -o.top_radius; u <= o.top_radius; ++u) {
          if (x + u < 0 || y + v < 0 || x + u >= b.cols || y + v >= b.rows) continue;
          const int d =
              rivage::flow::SiftDistance(pa.levels[0].at(x, y), pb.levels[0].at(x + u, y + v));
          if (d < best) {
            best = d;
            bf = cv::Vec2f(static_cast<float>(u), static_cast<float>(v));
          }
        }
      }
      naive.at<cv::Vec2f>(y, x) = bf;
    }
  }
  const double naive_energy =
      rivage::flow::SiftFlowEnergyOf(pa.levels[0], pb.levels[0], naive, cv::Mat(), o);
  EXPECT_LT(r.energy, naive_energy);
  // SiftFlowEnergyOf scores the solver's own flow as the solver does, up to the out-of-image
  // cost (a median over differently centred windows).
  EXPECT_NEAR(rivage::flow::SiftFlowEnergyOf(pa.levels[0], pb.levels[0], r.flow, cv::Mat(), o),
              r.energy, 0.05 * r.energy);
  EXPECT_GT(ShareWithFlow(r.flow, -3, 2, 6), 0.9);  // a(p) = b(p + (−3, 2))
}

TEST(SiftFlow, MaskChangesTheResult) {
  const cv::Mat big = testing::Texture(120, 100, 10);
  const cv::Mat a = testing::Crop(big, 10, 10, 64, 48);
  cv::Mat b = testing::Crop(big, 12, 10, 64, 48);
  cv::Mat noise(b.size(), CV_8U);
  cv::randu(noise, 0, 60);
  b = b + noise;
  cv::Mat mask = cv::Mat::zeros(a.size(), CV_8U);
  mask(cv::Rect(0, 24, 64, 24)).setTo(255);
  rivage::flow::SiftFlowOptions o = SmallOptions();
  o.consistency_threshold = 0;
  const rivage::flow::SiftFlowResult plain = rivage::flow::ComputeSiftFlow(a, b, cv::Mat(), o);
  const rivage::flow::SiftFlowResult masked = rivage::flow::ComputeSiftFlow(a, b, mask, o);
  EXPECT_GT(masked.data_energy, plain.data_energy);  // the bias weighs the data term up
  EXPECT_THROW(rivage::flow::ComputeSiftFlow(a, b, cv::Mat::zeros(10, 10, CV_8U), o), Error);
}

TEST(SiftFlow, RejectsBadInputAndCancels) {
  const cv::Mat a = testing::Texture(64, 48, 11);
  EXPECT_THROW(
      rivage::flow::ComputeSiftFlow(a, testing::Texture(60, 48, 12), cv::Mat(), SmallOptions()),
      Error);
  EXPECT_THROW(rivage::flow::ComputeSiftFlow(a, cv::Mat(), cv::Mat(), SmallOptions()), Error);
  rivage::flow::SiftFlowOptions deep = SmallOptions();
  deep.pyramid_levels = 8;
  EXPECT_THROW(rivage::flow::ComputeSiftFlow(a, a, cv::Mat(), deep), Error);
  Feedback feedback;
  feedback.Cancel();
  EXPECT_THROW(rivage::flow::ComputeSiftFlow(a, a, cv::Mat(), SmallOptions(), &feedback),
               Cancelled);
}

TEST(SiftFlow, ReportsProgress) {
  const cv::Mat a = testing::Texture(64, 48, 13);
  double last = -1;
  bool monotone = true;
  Feedback feedback([&](double f, const std::string&) {
    monotone = monotone && f >= last - 1e-12;
    last = f;
  });
  rivage::flow::ComputeSiftFlow(a, a, cv::Mat(), SmallOptions(), &feedback);
  EXPECT_TRUE(monotone);
  EXPECT_DOUBLE_EQ(last, 1.0);
}

}  // namespace
}  // namespace rivage
