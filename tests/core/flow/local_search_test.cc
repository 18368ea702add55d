#include "core/flow/local_search.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/flow/scene_match.h"
#include "core/util/error.h"
#include "tests/core/flow/test_images.h"

namespace rivage {
namespace {

// Two "surveys" of one textured scene, seen through a moving 64×48 window: survey 1 moves
// 6 px/s, survey 2 moves 4 px/s and starts elsewhere. Frames match exactly when they show
// the same window, so the best offset pair is known.
struct Scene {
  cv::Mat world = testing::Texture(260, 80, 21);
  cv::Mat Frame(int which, double t) const {
    const double x = which == 0 ? 100 + 6 * t : 118 + 4 * t;
    if (x < 0 || x + 64 > world.cols) return {};
    return testing::Crop(world, static_cast<int>(std::lround(x)), 16, 64, 48);
  }
};

TEST(LocalSearch, FindsTheMatchingOffsets) {
  // Survey 1 at +3 s shows x = 118; survey 2 at 0 s shows x = 118 as well.
  const Scene scene;
  flow::LocalSearchOptions o;
  o.flow.pyramid_levels = 2;
  const flow::LocalSearchResult r =
      flow::LocalSearch([&](int w, double t) { return scene.Frame(w, t); }, o);
  ASSERT_EQ(r.pairs.size(), 25u);
  ASSERT_GE(r.best, 0);
  EXPECT_DOUBLE_EQ(r.pairs[r.best].offset1_s, 3.0);
  EXPECT_DOUBLE_EQ(r.pairs[r.best].offset2_s, 0.0);
  EXPECT_EQ(r.flow.flow.size(), cv::Size(64, 48));
  EXPECT_EQ(cv::norm(r.image1, r.image2, cv::NORM_INF), 0.0);
}

TEST(LocalSearch, SkipsMissingFramesAndFailsWithoutAny) {
  const Scene scene;
  flow::LocalSearchOptions o;
  o.flow.pyramid_levels = 2;
  // Survey 2 has no frames before its candidate.
  const flow::LocalSearchResult r = flow::LocalSearch(
      [&](int w, double t) { return w == 1 && t < 0 ? cv::Mat() : scene.Frame(w, t); }, o);
  EXPECT_EQ(r.pairs.size(), 15u);
  EXPECT_THROW(flow::LocalSearch([](int, double) { return cv::Mat(); }, o), Error);
}

TEST(SceneMatching, SameSceneScoresLowerThanAnotherScene) {
  const cv::Mat world = testing::Texture(400, 200, 22, 3.0);
  const cv::Mat a = testing::Crop(world, 100, 50, 176, 120);
  const cv::Mat shifted = testing::Crop(world, 108, 54, 176, 120);
  const cv::Mat other = testing::Crop(world, 200, 70, 176, 120);
  const flow::SceneMatchOptions o;
  const flow::SceneDescriptor da = flow::ComputeSceneDescriptor(a, o);
  EXPECT_EQ(da.sift.width, 44);
  EXPECT_EQ(da.sift.height, 30);
  const double same = flow::SceneMatchingEnergy(da, flow::ComputeSceneDescriptor(shifted, o), o);
  const double diff = flow::SceneMatchingEnergy(da, flow::ComputeSceneDescriptor(other, o), o);
  EXPECT_LT(same, 0.7 * diff);
  EXPECT_DOUBLE_EQ(flow::SceneMatchingEnergy(a, shifted, o), same);
}

}  // namespace
}  // namespace rivage
