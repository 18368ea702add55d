#include "core/slam/frame_selection.h"

#include <gtest/gtest.h>

#include "core/geometry/symphony_pose.h"

namespace rivage {
namespace {

Survey TenFps(int rows) {
  Survey s;
  for (int i = 0; i < rows; ++i) {
    Frame f;
    f.t = 100.0 + 0.1 * i;
    f.seq = i;
    f.pan = kSymphonyPanStarboard;
    f.tilt = kSymphonyTilt;
    s.frames.push_back(f);
  }
  return s;
}

TEST(FrameSelection, AutomaticStepGivesHalfSecondSpacing) {
  Survey s = TenFps(50);
  const slam::FrameSelection sel = slam::SelectSlamFrames(s, slam::SlamOptions());
  EXPECT_EQ(sel.step, 5);
  ASSERT_EQ(sel.frames.size(), 10u);
  EXPECT_EQ(sel.frames[1].seq, 5);
  EXPECT_EQ(sel.skipped.at("frame_step"), 40);
  EXPECT_EQ(sel.segments, 1);
}

TEST(FrameSelection, SkipsUnusableRowsAndBreaksSegmentsOnPan) {
  Survey s = TenFps(30);
  for (int i = 10; i < 13; ++i) {
    s.frames[i].flags |= kFlagCameraMoving;
    s.frames[i].pan = 0.3;
  }
  s.frames[20].flags |= kFlagImageMissing;
  s.frames[21].flags |= kFlagGpsRepeat;
  slam::SlamOptions options;
  options.frame_step = 1;
  const slam::FrameSelection sel = slam::SelectSlamFrames(s, options);
  EXPECT_EQ(sel.frames.size(), 26u);
  EXPECT_EQ(sel.skipped.at("camera_moving"), 3);
  EXPECT_EQ(sel.skipped.at("image_missing"), 1);
  EXPECT_EQ(sel.segments, 2);
  EXPECT_EQ(sel.frames[9].segment, 0);
  EXPECT_EQ(sel.frames[10].seq, 13);
  EXPECT_EQ(sel.frames[10].segment, 1);
  // A stale GPS reading is used without its prior.
  for (const slam::SlamFrame& f : sel.frames) EXPECT_EQ(f.has_gps, f.seq != 21);
}

}  // namespace
}  // namespace rivage
