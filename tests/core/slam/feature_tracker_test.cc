#include "core/slam/feature_tracker.h"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

namespace rivage {
namespace {

// A blurred random texture, large enough to crop shifted views from.
cv::Mat Texture(int width, int height, int seed) {
  cv::Mat noise(height, width, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 255);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, cv::Size(0, 0), 2.0);
  cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
  return smooth;
}

TEST(FeatureTracker, FollowsAShiftingImage) {
  const cv::Mat world = Texture(500, 300, 1);
  slam::TrackerOptions options;
  slam::FeatureTracker tracker(options);
  // The view moves 3 px right and 1 px down per frame.
  for (int i = 0; i < 6; ++i) {
    tracker.AddImage(i, world(cv::Rect(60 - 3 * i, 40 - i, 352, 240)).clone(), false);
  }
  const std::vector<slam::FeatureTrack> tracks = tracker.Finish();
  int full = 0;
  for (const slam::FeatureTrack& track : tracks) {
    if (track.observations.size() < 6) continue;
    ++full;
    const Eigen::Vector2d motion =
        track.observations.back().pixel - track.observations.front().pixel;
    EXPECT_NEAR(motion.x(), 15.0, 0.3);
    EXPECT_NEAR(motion.y(), 5.0, 0.3);
  }
  EXPECT_GT(full, 100);
  EXPECT_LE(static_cast<int>(tracks.size()),
            options.max_features + 300);  // re-detection stays bounded
}

TEST(FeatureTracker, SpreadsCornersOverTheGridAndCapsThem) {
  slam::TrackerOptions options;
  options.max_features = 120;
  slam::FeatureTracker tracker(options);
  tracker.AddImage(0, Texture(704, 480, 2), false);
  EXPECT_EQ(tracker.LiveTracks(), 120);
  const std::vector<slam::FeatureTrack> tracks = tracker.Finish();
  // Every column band of the grid gets corners.
  std::vector<int> per_band(options.grid_cols, 0);
  for (const slam::FeatureTrack& t : tracks)
    ++per_band[static_cast<int>(t.observations[0].pixel.x() / (704.0 / options.grid_cols))];
  for (int count : per_band) EXPECT_GT(count, 0);
}

TEST(FeatureTracker, FindsNothingInFlatSkyAndBreaksOnNewSegment) {
  slam::FeatureTracker tracker{slam::TrackerOptions()};
  cv::Mat image = Texture(352, 240, 3);
  image(cv::Rect(0, 0, 352, 120)).setTo(200);  // flat sky on top
  tracker.AddImage(0, image, false);
  tracker.AddImage(1, image, false);
  tracker.AddImage(2, image, true);  // the camera panned: every track ends
  const std::vector<slam::FeatureTrack> tracks = tracker.Finish();
  ASSERT_FALSE(tracks.empty());
  int spanning = 0;
  for (const slam::FeatureTrack& t : tracks) spanning += t.observations.size() == 2;
  EXPECT_GT(spanning, 50);  // frames 0 -> 1 tracked
  for (const slam::FeatureTrack& t : tracks) {
    for (const slam::TrackObservation& o : t.observations) EXPECT_GT(o.pixel.y(), 110.0);
    // No track crosses the segment break.
    EXPECT_TRUE(t.observations.back().frame < 2 || t.observations.front().frame == 2);
  }
}

// Two depths seen sideways at a far frame step: the far band (top) shifts 16 px, the near
// band (bottom) 40 px, beyond what KLT reaches from a zero start with one pyramid level.
// Counts the near band's features tracked to the right place.
int NearTracks(const slam::TrackerOptions& options) {
  const cv::Mat far = Texture(700, 240, 4), near = Texture(700, 240, 5);
  slam::FeatureTracker tracker(options);
  for (int i = 0; i < 2; ++i) {
    cv::Mat view(480, 352, CV_8UC1);
    far(cv::Rect(200 - 16 * i, 0, 352, 240)).copyTo(view(cv::Rect(0, 0, 352, 240)));
    near(cv::Rect(200 - 40 * i, 0, 352, 240)).copyTo(view(cv::Rect(0, 240, 352, 240)));
    tracker.AddImage(i, view, false);
  }
  int tracked = 0;
  for (const slam::FeatureTrack& t : tracker.Finish()) {
    if (t.observations.size() != 2 || t.observations[0].pixel.y() < 330) continue;
    const Eigen::Vector2d motion = t.observations[1].pixel - t.observations[0].pixel;
    tracked += std::abs(motion.x() - 40.0) < 0.5 && std::abs(motion.y()) < 0.5;
  }
  return tracked;
}

TEST(FeatureTracker, RetriesLostFeaturesFromLargerShifts) {
  slam::TrackerOptions options;
  options.klt_levels = 1;
  const int with_retry = NearTracks(options);
  options.retry_shift_factors.clear();
  const int without = NearTracks(options);
  EXPECT_GT(with_retry, 20) << without;
  EXPECT_LT(without, with_retry / 4);
}

TEST(FeatureTracker, RejectsColourImages) {
  slam::FeatureTracker tracker{slam::TrackerOptions()};
  EXPECT_THROW(tracker.AddImage(0, cv::Mat(10, 10, CV_8UC3, cv::Scalar(0)), false), Error);
}

}  // namespace
}  // namespace rivage
