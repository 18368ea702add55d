#include "core/flow/sift_flow.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/flow/big_block_arena.h"
#include "core/flow/dual_layer_bp.h"
#include "core/flow/flow_eval.h"
#include "core/flow/flow_tools.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "tests/core/flow/test_images.h"

namespace rivage {
namespace {

flow::SiftFlowOptions SmallOptions() {
  flow::SiftFlowOptions o;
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
  const flow::SiftFlowResult r = flow::ComputeSiftFlow(a, b, cv::Mat(), SmallOptions());
  ASSERT_EQ(r.flow.size(), a.size());
  EXPECT_GT(ShareWithFlow(r.flow, 6, -3, 8), 0.97);
  EXPECT_GT(r.consistent_fraction, 0.95);
  EXPECT_EQ(r.levels.size(), 3u);
  EXPECT_NEAR(r.normalized_energy, r.energy / (96.0 * 72.0), 1e-9);
  // The warped image reproduces a where the match is inside b.
  const cv::Mat warped = flow::WarpByFlow(b, r.flow);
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
  flow::SiftFlowOptions full = SmallOptions();
  full.consistency_level = 0;
  const flow::SiftFlowResult r0 = flow::ComputeSiftFlow(a, b, cv::Mat(), full);
  const flow::SiftFlowResult r1 = flow::ComputeSiftFlow(a, b, cv::Mat(), SmallOptions());
  EXPECT_EQ(cv::norm(r0.flow, r1.flow, cv::NORM_INF), 0.0);  // the forward flow is the same
  // ...as without the check, where the full-resolution descriptors are made once (with the
  // half-resolution check they are dropped during the coarse levels and made again).
  flow::SiftFlowOptions none = SmallOptions();
  none.consistency_threshold = 0;
  const flow::SiftFlowResult rn = flow::ComputeSiftFlow(a, b, cv::Mat(), none);
  EXPECT_EQ(cv::norm(rn.flow, r1.flow, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(rn.cost, r1.cost, cv::NORM_INF), 0.0);
  EXPECT_EQ(rn.energy, r1.energy);
  EXPECT_EQ(rn.data_energy, r1.data_energy);
  EXPECT_TRUE(rn.consistency.empty());
  EXPECT_GT(r0.consistent_fraction, 0.9);
  EXPECT_GT(r1.consistent_fraction, 0.9);
  EXPECT_NEAR(r1.consistent_fraction, r0.consistent_fraction, 0.05);
  flow::SiftFlowOptions bad = SmallOptions();
  bad.consistency_level = -1;
  EXPECT_THROW(flow::ComputeSiftFlow(a, b, cv::Mat(), bad), Error);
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
  const flow::SiftFlowResult r = flow::ComputeSiftFlow(a, b, cv::Mat(), SmallOptions());
  const flow::FlowErrorStats s = flow::EvaluateAgainstFlow(r.flow, truth, inner);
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
  cv::RNG rng(3);  // its own generator, as in MaskChangesTheResult
  rng.fill(noise, cv::RNG::UNIFORM, 0, 40);
  b = b + noise;  // make the data term ambiguous in places
  flow::SiftFlowOptions o;
  o.pyramid_levels = 1;
  o.consistency_threshold = 0;
  const flow::SiftPyramid pa = flow::BuildSiftPyramid(a, o), pb = flow::BuildSiftPyramid(b, o);
  const flow::SiftFlowResult r = flow::SiftFlowOnPyramids(pa, pb, cv::Mat(), o, 0, nullptr);
  cv::Mat naive(a.size(), CV_32FC2);
  for (int y = 0; y < a.rows; ++y) {
    for (int x = 0; x < a.cols; ++x) {
      int best = 1 << 30;
      cv::Vec2f bf(0, 0);
      for (int v = -o.top_radius; v <= o.top_radius; ++v) {
        for (int u = -o.top_radius; u <= o.top_radius; ++u) {
          if (x + u < 0 || y + v < 0 || x + u >= b.cols || y + v >= b.rows) continue;
          const int d = flow::SiftDistance(pa.levels[0].at(x, y), pb.levels[0].at(x + u, y + v));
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
      flow::SiftFlowEnergyOf(pa.levels[0], pb.levels[0], naive, cv::Mat(), o);
  EXPECT_LT(r.energy, naive_energy);
  // SiftFlowEnergyOf scores the solver's own flow as the solver does, up to the out-of-image
  // cost (a median over differently centred windows).
  EXPECT_NEAR(flow::SiftFlowEnergyOf(pa.levels[0], pb.levels[0], r.flow, cv::Mat(), o), r.energy,
              0.05 * r.energy);
  EXPECT_GT(ShareWithFlow(r.flow, -3, 2, 6), 0.9);  // a(p) = b(p + (−3, 2))
}

// A flow continued from a coarser call (what ComputeSiftFlow does to run the finest level on
// every core) is the one-call flow to the bit; the costed hook sees each level once, after which
// the level's descriptors are not read (freed here), and the cost image is the descriptors' L1
// distance at the flow.
TEST(SiftFlow, ContinuedFromACoarserLevelGivesTheOneCallFlow) {
  const cv::Mat a = testing::Texture(112, 84, 8, 2.0);
  const cv::Mat m = cv::getRotationMatrix2D(cv::Point2f(50, 40), 3.0, 1.05);
  cv::Mat b;
  cv::warpAffine(a, b, m, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  flow::SiftFlowOptions o = SmallOptions();
  o.consistency_threshold = 0;
  const flow::SiftPyramid pa = flow::BuildSiftPyramid(a, o), pb = flow::BuildSiftPyramid(b, o);
  const flow::SiftFlowResult one = flow::SiftFlowOnPyramids(pa, pb, cv::Mat(), o, 0, nullptr);
  const flow::SiftFlowResult coarse = flow::SiftFlowOnPyramids(pa, pb, cv::Mat(), o, 1, nullptr);
  ASSERT_EQ(coarse.flow.cols, pa.levels[1].width);
  flow::SiftPyramid qa = pa, qb = pb;
  std::vector<int> seen;
  const flow::SiftFlowResult two =
      flow::SiftFlowOnPyramids(qa, qb, cv::Mat(), o, 0, nullptr, nullptr, &coarse, [&](int k) {
        seen.push_back(k);
        qa.levels[k].data.clear();
        qa.levels[k].data.shrink_to_fit();
        qb.levels[k].data.clear();
        qb.levels[k].data.shrink_to_fit();
      });
  EXPECT_EQ(seen, std::vector<int>{0});
  EXPECT_EQ(cv::norm(one.flow, two.flow, cv::NORM_INF), 0.0);
  EXPECT_EQ(one.energy, two.energy);
  EXPECT_EQ(one.data_energy, two.data_energy);
  ASSERT_EQ(two.levels.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(two.levels[i].energy, one.levels[i].energy) << i;
  int inside = 0;
  for (int y = 0; y < a.rows; ++y) {
    for (int x = 0; x < a.cols; ++x) {
      const cv::Vec2f f = two.flow.at<cv::Vec2f>(y, x);
      const int qx = x + static_cast<int>(f[0]), qy = y + static_cast<int>(f[1]);
      const float c = two.cost.at<float>(y, x);
      if (qx < 0 || qy < 0 || qx >= a.cols || qy >= a.rows) {
        EXPECT_EQ(c, -1.0f) << x << "," << y;
        continue;
      }
      ++inside;
      ASSERT_EQ(c, flow::SiftDistance(pa.levels[0].at(x, y), pb.levels[0].at(qx, qy)))
          << x << "," << y;
    }
  }
  EXPECT_GT(inside, a.cols * a.rows / 2);
  EXPECT_EQ(cv::norm(one.cost, two.cost, cv::NORM_INF), 0.0);
  // A "coarser" flow of a size no coarser level has is refused.
  flow::SiftFlowResult wrong;
  wrong.flow = cv::Mat::zeros(5, 5, CV_32FC2);
  EXPECT_THROW(flow::SiftFlowOnPyramids(pa, pb, cv::Mat(), o, 0, nullptr, nullptr, &wrong), Error);
}

// The finest level made row by row where the data term reads it (BuildSiftPyramid with
// keep_finest false, ComputeSiftFlow's default) gives the flow of the kept one to the bit.
TEST(SiftFlow, StreamedFinestLevelGivesTheKeptOnesFlow) {
  const cv::Mat a = testing::Texture(97, 70, 21, 2.0);
  const cv::Mat m = cv::getRotationMatrix2D(cv::Point2f(40, 30), -2.0, 1.03);
  cv::Mat b;
  cv::warpAffine(a, b, m, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  flow::SiftFlowOptions o = SmallOptions();
  o.consistency_threshold = 0;
  const flow::SiftPyramid kept = flow::BuildSiftPyramid(a, o), pb = flow::BuildSiftPyramid(b, o);
  const flow::SiftPyramid streamed = flow::BuildSiftPyramid(a, o, /*keep_finest=*/false);
  ASSERT_NE(streamed.finest_rows, nullptr);
  EXPECT_TRUE(streamed.levels[0].empty());
  EXPECT_EQ(streamed.levels[0].width, 97);
  EXPECT_EQ(streamed.levels[0].height, 70);
  ASSERT_EQ(streamed.levels.size(), kept.levels.size());
  for (size_t k = 1; k < kept.levels.size(); ++k) {
    EXPECT_EQ(streamed.levels[k].data, kept.levels[k].data) << k;
  }
  for (const int threads : {1, 2}) {
    o.num_threads = threads;
    const flow::SiftFlowResult one = flow::SiftFlowOnPyramids(kept, pb, cv::Mat(), o, 0, nullptr);
    const flow::SiftFlowResult two =
        flow::SiftFlowOnPyramids(streamed, pb, cv::Mat(), o, 0, nullptr);
    EXPECT_EQ(cv::norm(one.flow, two.flow, cv::NORM_INF), 0.0) << threads;
    EXPECT_EQ(one.energy, two.energy) << threads;
    EXPECT_EQ(cv::norm(one.cost, two.cost, cv::NORM_INF), 0.0) << threads;
  }
  // Image 2's descriptors cannot be streamed: the data term reads them anywhere.
  EXPECT_THROW(flow::SiftFlowOnPyramids(kept, streamed, cv::Mat(), o, 0, nullptr), Error);
  // Rivage's earlier descriptor has no rows on demand: its level 0 is kept.
  flow::SiftFlowOptions lowe = o;
  lowe.sift.descriptor = flow::SiftDescriptor::kLowe;
  const flow::SiftPyramid lp = flow::BuildSiftPyramid(a, lowe, false);
  EXPECT_EQ(lp.finest_rows, nullptr);
  EXPECT_FALSE(lp.levels[0].empty());
}

// The caller's work beside the pyramids (rivage-cli register faults its memory in there) runs
// once and changes nothing in the result, on one thread or two.
TEST(SiftFlow, WorkBesideThePyramidsRunsOnceAndChangesNothing) {
  const cv::Mat a = testing::Texture(96, 72, 23, 2.0);
  const cv::Mat b = testing::Crop(testing::Texture(120, 96, 23, 2.0), 3, 5, 96, 72);
  for (const int threads : {1, 2}) {
    flow::SiftFlowOptions o = SmallOptions();
    o.num_threads = threads;
    const flow::SiftFlowResult plain = flow::ComputeSiftFlow(a, b, cv::Mat(), o);
    int calls = 0;
    const flow::SiftFlowResult beside =
        flow::ComputeSiftFlow(a, b, cv::Mat(), o, nullptr, [&] { ++calls; });
    EXPECT_EQ(calls, 1) << threads;
    EXPECT_EQ(cv::norm(plain.flow, beside.flow, cv::NORM_INF), 0.0) << threads;
    EXPECT_EQ(plain.energy, beside.energy) << threads;
    EXPECT_EQ(cv::norm(plain.consistency, beside.consistency, cv::NORM_INF), 0.0) << threads;
  }
}

// SiftFlowArenaPeak, what register faults in ahead, is what ComputeSiftFlow's big blocks reach:
// not much above (each MB too many costs ~1.3 ms here, docs/benchmarks.md), and below by at
// most 2 % (two flows' blocks come in an order that varies from run to run; what goes beyond
// the reserve faults in where it is used).
TEST(SiftFlow, ArenaPeakEstimateCoversThePeak) {
  if (!flow::kBigBlockArenaInUse) GTEST_SKIP() << "no arena under AddressSanitizer";
  flow::BigBlockArena& arena = flow::BigBlockArena::Get();
  struct Case {
    const char* name;
    int width, height, threads;
    flow::SiftFlowOptions options;
    double above = 1.0 / 8;  // how far above the peak the estimate may lie
  };
  std::vector<Case> cases;
  flow::SiftFlowOptions o;  // the defaults: 5 levels, the check at half resolution
  cases.push_back({"default", 320, 240, 2, o});
  cases.push_back({"default", 161, 97, 2, o});
  cases.push_back({"default", 160, 120, 1, o});
  cases.push_back({"default", 128, 96, 3, o});
  flow::SiftFlowOptions full = o;
  full.consistency_level = 0;
  // Both flows to full resolution side by side: their messages grow level by level, each at
  // its own pace, so the peak moves by a fifth from run to run.
  cases.push_back({"full-resolution check", 160, 120, 2, full, 0.4});
  flow::SiftFlowOptions none = o;
  none.consistency_threshold = 0;
  cases.push_back({"no check", 160, 120, 2, none});
  flow::SiftFlowOptions release = o;
  release.UseReleaseModel();
  cases.push_back({"release model", 160, 120, 2, release});
  flow::SiftFlowOptions lowe = o;
  lowe.sift.descriptor = flow::SiftDescriptor::kLowe;
  cases.push_back({"lowe descriptor", 160, 120, 2, lowe});
  for (Case& c : cases) {
    SCOPED_TRACE(std::string(c.name) + " " + std::to_string(c.width) + "x" +
                 std::to_string(c.height) + " threads " + std::to_string(c.threads));
    c.options.num_threads = c.threads;
    cv::Mat a = testing::Texture(c.width, c.height, 31, 2.0), b;
    cv::merge(std::vector<cv::Mat>{a, 255 - a, a / 2}, a);
    const cv::Mat m =
        cv::getRotationMatrix2D(cv::Point2f(c.width / 2.0f, c.height / 2.0f), 2.0, 1.02);
    cv::warpAffine(a, b, m, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    const size_t before = arena.used_bytes();
    arena.ResetPeak();
    flow::ComputeSiftFlow(a, b, cv::Mat(), c.options);
    const size_t peak = arena.peak_used_bytes() - before;
    const size_t estimate = flow::SiftFlowArenaPeak(c.width, c.height, c.options);
    std::printf("%s %dx%d, %d threads: peak %.2f MB, estimate %.2f MB\n", c.name, c.width, c.height,
                c.threads, peak / 1e6, estimate / 1e6);
    EXPECT_GE(estimate + estimate / 50, peak);
    EXPECT_LE(estimate, peak * (1 + c.above));
  }
}

TEST(SiftFlow, MaskChangesTheResult) {
  // Two motions: B's upper half is A moved by (2, 0), its lower half A moved by (-2, 0), and
  // noise makes the data ambiguous; where the halves meet, smoothness must pick a side. The
  // mask weighs the lower half up, so its motion should win more of the seam.
  const cv::Mat big = testing::Texture(120, 100, 10);
  const cv::Mat a = testing::Crop(big, 10, 10, 64, 48);
  cv::Mat b = testing::Crop(big, 12, 10, 64, 48);
  testing::Crop(big, 8, 34, 64, 24).copyTo(b(cv::Rect(0, 24, 64, 24)));
  cv::Mat noise(b.size(), CV_8U);
  // Its own generator: cv::randu's global one would give noise that depends on which tests
  // ran before in the process (with some filters this test failed).
  cv::RNG rng(4);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 60);
  b = b + noise;
  cv::Mat mask = cv::Mat::zeros(a.size(), CV_8U);
  mask(cv::Rect(0, 24, 64, 24)).setTo(255);
  flow::SiftFlowOptions o;
  o.pyramid_levels = 1;  // one level: the energies below are the solver's own objective
  o.consistency_threshold = 0;
  const flow::SiftPyramid pa = flow::BuildSiftPyramid(a, o), pb = flow::BuildSiftPyramid(b, o);
  const flow::SiftFlowResult plain = flow::SiftFlowOnPyramids(pa, pb, cv::Mat(), o, 0, nullptr);
  const flow::SiftFlowResult masked = flow::SiftFlowOnPyramids(pa, pb, mask, o, 0, nullptr);
  // The mask changes the solution itself (not only how it is scored): some pixels move...
  cv::Mat moved;
  cv::compare(plain.flow.reshape(1), masked.flow.reshape(1), moved, cv::CMP_NE);
  EXPECT_GT(cv::countNonZero(moved), 0) << "the mask left the flow as it was";
  // ...towards what the masked objective asks: the masked solution scores worse under the
  // unmasked energy than the unmasked solution does, and at most 0.5 % worse under the masked one.
  // BP is approximate: over 16 noises the two masked energies differ by −0.1 % to +0.4 %, either
  // way (the strict comparison failed on 6 of them), the unmasked ones always one way.
  const double masked_on_masked =
      flow::SiftFlowEnergyOf(pa.levels[0], pb.levels[0], masked.flow, mask, o);
  const double plain_on_masked =
      flow::SiftFlowEnergyOf(pa.levels[0], pb.levels[0], plain.flow, mask, o);
  EXPECT_LT(masked_on_masked, plain_on_masked * 1.005);
  EXPECT_GT(flow::SiftFlowEnergyOf(pa.levels[0], pb.levels[0], masked.flow, cv::Mat(), o),
            flow::SiftFlowEnergyOf(pa.levels[0], pb.levels[0], plain.flow, cv::Mat(), o));
  EXPECT_THROW(flow::ComputeSiftFlow(a, b, cv::Mat::zeros(10, 10, CV_8U), SmallOptions()), Error);
}

// The forward-backward check against flows whose consistency is known by construction:
// forward (2, 0) everywhere, backward (-2, 0) except in a block where it disagrees.
TEST(SiftFlow, ConsistencyMapRejectsExactlyTheInconsistentPixels) {
  const cv::Mat forward(30, 40, CV_32FC2, cv::Scalar(2, 0));
  cv::Mat backward(30, 40, CV_32FC2, cv::Scalar(-2, 0));
  backward(cv::Rect(20, 10, 8, 6)).setTo(cv::Scalar(3, 3));  // B's block points elsewhere
  double fraction = -1;
  const cv::Mat map = flow::ConsistencyMap(forward, backward, 1.0f, &fraction);
  int inside = 0, good = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const int bx = x + 2;  // where A's pixel lands in B
      const bool lands_inside = bx < 40;
      const bool lands_in_block = bx >= 20 && bx < 28 && y >= 10 && y < 16;
      const uint8_t want = lands_inside && !lands_in_block ? 255 : 0;
      EXPECT_EQ(map.at<uint8_t>(y, x), want) << "(" << x << ", " << y << ")";
      inside += lands_inside;
      good += want == 255;
    }
  EXPECT_DOUBLE_EQ(fraction, static_cast<double>(good) / inside);
  // Within the threshold still counts: a backward flow off by 0.9 px is consistent.
  const cv::Mat close =
      flow::ConsistencyMap(forward, cv::Mat(30, 40, CV_32FC2, cv::Scalar(-2.9, 0)), 1.0f, nullptr);
  EXPECT_EQ(cv::countNonZero(close), 38 * 30);
}

// End to end through flow::ComputeSiftFlow: a block of B covered by something that moved (an
// occlusion) sends the backward flow elsewhere, so the check must reject most of A's pixels
// hidden behind it and keep most of the rest; under the default model and the previous one.
// The scene was 96 x 72 with a 12 px jump until the release's pyramid became the default: it
// blurs the coarse levels more, and there its backward flow took the background's motion over
// the whole block. Where a block this small sits against the coarse levels' grid matters for
// both models (measured: 4 px further right, the default's backward flow misses it).
TEST(SiftFlow, ConsistencyRejectsAnOccludedBlock) {
  const cv::Mat big = testing::Texture(170, 130, 21);
  const cv::Mat a = testing::Crop(big, 20, 20, 128, 96);
  cv::Mat b = testing::Crop(big, 16, 20, 128, 96);  // a(p) = b(p + (4, 0))
  const cv::Rect block(52, 24, 24, 24);             // in B
  // The block shows what A has 16 px to the left (a repeated structure moved in front):
  // B's block matches back 16 px left, while A's pixels there are hidden in B.
  a(cv::Rect(block.x - 16, block.y, block.width, block.height)).copyTo(b(block));
  for (const bool previous : {false, true}) {
    SCOPED_TRACE(previous ? "previous default model" : "default model");
    flow::SiftFlowOptions o;
    if (previous) o.UsePreviousDefaultModel();
    const flow::SiftFlowResult r = flow::ComputeSiftFlow(a, b, cv::Mat(), o);
    ASSERT_EQ(r.consistency.size(), a.size());
    // A's pixels that see the block's inside (x + 4 in [56, 72)), 4 px clear of its edges.
    const cv::Rect occluded(block.x, block.y + 4, block.width - 8, block.height - 8);
    const cv::Rect clear(8, 64, 112, 24);  // far from the block and the borders
    const double rejected =
        1.0 - cv::countNonZero(r.consistency(occluded)) / static_cast<double>(occluded.area());
    const double kept = cv::countNonZero(r.consistency(clear)) / static_cast<double>(clear.area());
    EXPECT_GT(rejected, 0.5) << "an occluded block passed the forward-backward check";
    EXPECT_GT(kept, 0.95);
    // A's pixels hidden in B (x in [60, 72), 24 rows) are 2.3 % of the image.
    EXPECT_LT(r.consistent_fraction, 0.98);
  }
}

TEST(SiftFlow, RejectsBadInputAndCancels) {
  const cv::Mat a = testing::Texture(64, 48, 11);
  EXPECT_THROW(flow::ComputeSiftFlow(a, testing::Texture(60, 48, 12), cv::Mat(), SmallOptions()),
               Error);
  EXPECT_THROW(flow::ComputeSiftFlow(a, cv::Mat(), cv::Mat(), SmallOptions()), Error);
  flow::SiftFlowOptions deep = SmallOptions();
  deep.pyramid_levels = 8;
  EXPECT_THROW(flow::ComputeSiftFlow(a, a, cv::Mat(), deep), Error);
  Feedback feedback;
  feedback.Cancel();
  EXPECT_THROW(flow::ComputeSiftFlow(a, a, cv::Mat(), SmallOptions(), &feedback), Cancelled);
}

TEST(SiftFlow, ReportsProgress) {
  const cv::Mat a = testing::Texture(64, 48, 13);
  double last = -1;
  bool monotone = true;
  Feedback feedback([&](double f, const std::string&) {
    monotone = monotone && f >= last - 1e-12;
    last = f;
  });
  flow::ComputeSiftFlow(a, a, cv::Mat(), SmallOptions(), &feedback);
  EXPECT_TRUE(monotone);
  EXPECT_DOUBLE_EQ(last, 1.0);
}

}  // namespace
}  // namespace rivage
