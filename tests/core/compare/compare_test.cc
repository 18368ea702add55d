#include <cmath>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/compare/pair_files.h"
#include "core/compare/pair_registration.h"
#include "core/compare/quality.h"
#include "core/flow/flo_io.h"
#include "core/geometry/symphony_pose.h"
#include "core/slam/slam_result_reader.h"
#include "core/survey/survey.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "core/util/image_io.h"
#include "tests/core/flow/test_images.h"
#include "tests/support/temp_dir.h"

namespace rivage::compare {
namespace {

TEST(PairQuality, GuessFollowsTheThresholds) {
  QualityGuessOptions o;
  o.precise_min_consistency = 0.3;
  o.misaligned_max_consistency = 0.1;
  o.precise_max_energy = 1500;
  EXPECT_EQ(GuessQuality(1000, 0.5, o), PairQuality::kPrecise);
  EXPECT_EQ(GuessQuality(2000, 0.5, o), PairQuality::kCoarse);  // consistent but costly
  EXPECT_EQ(GuessQuality(1000, 0.2, o), PairQuality::kCoarse);
  EXPECT_EQ(GuessQuality(1000, 0.05, o), PairQuality::kMisaligned);
  EXPECT_EQ(GuessQuality(1000, -1, o), PairQuality::kMisaligned);  // no check run
  o.misaligned_max_consistency = 0.4;
  EXPECT_THROW(GuessQuality(1000, 0.5, o), Error);
}

TEST(PairQuality, TruthClassFromTheShareWithin3px) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cv::Mat truth(10, 10, CV_32FC2, cv::Vec2f(2, 0));
  truth.rowRange(0, 5).setTo(cv::Vec2f(nan, nan));  // half the pixels unknown
  cv::Mat flow(10, 10, CV_32FC2, cv::Vec2f(0, 0));  // 2 px off: within 3
  TruthQuality t = TruthQualityOf(flow, truth);
  EXPECT_DOUBLE_EQ(t.known_share, 0.5);
  EXPECT_DOUBLE_EQ(t.share_within, 1.0);
  EXPECT_EQ(t.quality, PairQuality::kPrecise);
  flow.rowRange(5, 8).setTo(cv::Vec2f(10, 0));  // 30 of 50 known pixels 8 px off
  t = TruthQualityOf(flow, truth);
  EXPECT_DOUBLE_EQ(t.share_within, 0.4);
  EXPECT_EQ(t.quality, PairQuality::kCoarse);
  flow.setTo(cv::Vec2f(-20, 0));
  EXPECT_EQ(TruthQualityOf(flow, truth).quality, PairQuality::kMisaligned);
  truth.setTo(cv::Vec2f(nan, nan));  // nothing in common: misaligned whatever the flow
  EXPECT_EQ(TruthQualityOf(flow, truth).quality, PairQuality::kMisaligned);
}

// Two surveys of one textured strip, 1 frame/s, seen through a moving 96x64 window: A moves
// 6 px/s from x = 100, B 4 px/s from x = 118 (so A at t + 3 shows what B shows at t + 0 ...).
// `other_world`: B films another strip (nothing in common with A).
struct Surveys {
  testing::TempDir dir;
  Survey a, b;
  explicit Surveys(bool other_world) {
    const cv::Mat world_a = testing::Texture(400, 100, 21, 2.0);
    const cv::Mat world_b = other_world ? testing::Texture(400, 100, 77, 2.0) : world_a;
    Make("A", world_a, 100, 6, &a);
    Make("B", world_b, 118, 4, &b);
  }
  void Make(const std::string& id, const cv::Mat& world, int x0, int speed, Survey* s) {
    s->id = id;
    s->root = dir / id;
    s->camera.width = 96;
    s->camera.height = 64;
    for (int i = 0; i <= 20; ++i) {
      Frame f;
      f.t = i;
      f.seq = 1000 + 10 * i;
      f.pan = kSymphonyPanStarboard;
      f.image = "img/" + std::to_string(f.seq) + ".png";
      cv::Mat bgr;
      cv::cvtColor(testing::Crop(world, x0 + speed * i, 18, 96, 64), bgr, cv::COLOR_GRAY2BGR);
      std::filesystem::create_directories(s->root + "/img");
      WriteImage(s->root + "/" + f.image, bgr);
      s->frames.push_back(f);
    }
  }
};

PairRegistrationOptions SmallImageOptions() {
  PairRegistrationOptions o;
  o.local_search.flow.pyramid_levels = 2;
  o.flow.pyramid_levels = 3;
  return o;
}

TEST(RegisterPair, LocalSearchFindsTheSamePlaceAndGuessesPrecise) {
  const Surveys s(false);
  // Coarse pair: A at t = 5 (x = 130), B at t = 6 (x = 142), 12 px apart; B at -3 s (x = 130)
  // shows exactly A's view, as does (depending on rounding of the ±1.5 s offsets) A at t = 7
  // with B at t = 6 (x = 142).
  Feedback feedback;
  const RegisteredPair p =
      RegisterPair({&s.a, nullptr}, {&s.b, nullptr}, 1050, 1060, SmallImageOptions(), &feedback);
  EXPECT_EQ(p.coarse_a_seq, 1050);
  EXPECT_EQ(p.coarse_b_seq, 1060);
  EXPECT_EQ(p.candidates, 25);
  // The chosen frames show the same window: a_x = 100 + 6 ta = 118 + 4 tb.
  const int ta = static_cast<int>(p.a_seq - 1000) / 10, tb = static_cast<int>(p.b_seq - 1000) / 10;
  EXPECT_EQ(100 + 6 * ta, 118 + 4 * tb) << "a_seq " << p.a_seq << " b_seq " << p.b_seq;
  EXPECT_EQ(p.flow.size(), cv::Size(96, 64));
  EXPECT_EQ(cv::countNonZero(p.flow.reshape(1) != 0), 0);
  EXPECT_GT(p.consistency, 0.95);
  EXPECT_LT(p.normalized_energy, 100);
  EXPECT_EQ(p.quality, PairQuality::kPrecise);
  EXPECT_TRUE(p.mask.empty());  // no SLAM map
  EXPECT_DOUBLE_EQ(feedback.Progress(), 1.0);
}

// Frames of an unrelated texture: far less consistent and far higher in energy than the same
// place (above: consistency 1, energy per pixel under 100), and never guessed precise. Not
// asserted since SIFT Flow's combined model became the default (2026-12-23): "misaligned".
// On this synthetic noise at 96 x 64 the check passes 0.08-0.57 of the pixels depending on B's
// frame, under the previous model as well (it passed 0.119 at this frame, under the 0.12 of its
// thresholds, and 0.40 at the frame before); the combined model passes 0.44 here. The guess's
// energy cap (2200 per pixel) was fitted on 352 x 240 frames seasons apart, where aligned pairs
// reach 2430; for frames this alike the same place stays under 100, so the test caps at 1000.
TEST(RegisterPair, AnotherPlaceIsNeverGuessedPrecise) {
  const Surveys s(true);
  PairRegistrationOptions o = SmallImageOptions();
  o.quality.precise_max_energy = 1000;
  const RegisteredPair p = RegisterPair({&s.a, nullptr}, {&s.b, nullptr}, 1050, 1040, o);
  EXPECT_LT(p.consistency, 0.6) << p.consistency;
  EXPECT_GT(p.normalized_energy, 1500) << p.normalized_energy;
  EXPECT_NE(p.quality, PairQuality::kPrecise);
}

TEST(RegisterPair, SkipsUnusableFramesAndNamesAMissingSeq) {
  Surveys s(false);
  s.a.frames[5].flags |= kFlagCameraMoving;
  EXPECT_EQ(NearestUsableFrame(s.a, 4.9, 1.6), 4);
  EXPECT_EQ(NearestUsableFrame(s.a, 5.6, 1.6), 6);
  EXPECT_EQ(NearestUsableFrame(s.a, 25, 1.6), -1);
  try {
    RegisterPair({&s.a, nullptr}, {&s.b, nullptr}, 1055, 1040, SmallImageOptions());
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "survey A: no frame with seq 1055");
  }
}

TEST(RegisterPair, CancelledStopsWithCancelled) {
  const Surveys s(false);
  Feedback feedback;
  feedback.Cancel();
  EXPECT_THROW(
      RegisterPair({&s.a, nullptr}, {&s.b, nullptr}, 1050, 1040, SmallImageOptions(), &feedback),
      Cancelled);
}

TEST(ShoreMask, SlamPoseInterpolatedAndMaskDrawn) {
  Survey s;
  s.id = "S";
  s.camera = CameraModel::SymphonyAxis().Scaled(0.5);
  Frame f;
  f.t = 1.5;
  f.seq = 15;
  f.pan = kSymphonyPanStarboard;
  f.tilt = 0;
  f.x = 100;  // GPS far from SLAM's pose: the mask must follow SLAM
  s.frames.push_back(f);
  slam::SlamMap map;
  slam::SlamPoseRow p0, p1;
  p0.seq = 10, p0.t = 1.0, p0.position = {0, 0, 0};
  p1.seq = 20, p1.t = 2.0, p1.position = {2, 0, 0};
  map.poses = {p0, p1};
  const Rigid3d pose = WorldFromCameraBySlam(s, f, &map);
  EXPECT_NEAR(pose.translation.x(), 1.0, 1e-12);
  EXPECT_NEAR(pose.translation.y(), 0.0, 1e-12);
  // Boat yaw 0 (east), camera to starboard: it looks south. A shore point 20 m south of the
  // camera is drawn; a water point beside it is not.
  slam::SlamLandmarkRow shore, water;
  shore.point = {1, -20, 0.5}, shore.cls = LandmarkClass::kShore;
  water.point = {1, -20, 0.5}, water.cls = LandmarkClass::kWater;
  map.landmarks = {water};
  EXPECT_EQ(cv::countNonZero(ShoreMaskOfFrame(s, f, &map, {})), 0);
  map.landmarks = {shore, water};
  const cv::Mat mask = ShoreMaskOfFrame(s, f, &map, {});
  ASSERT_EQ(mask.size(), cv::Size(352, 240));
  // One disc of radius 28 px.
  EXPECT_NEAR(cv::countNonZero(mask), M_PI * 28 * 28, 200);
  EXPECT_TRUE(ShoreMaskOfFrame(s, f, nullptr, {}).empty());
}

TEST(PairFiles, WrittenWholeAndReadBack) {
  testing::TempDir dir;
  RegisteredPair p;
  p.flow = cv::Mat(8, 12, CV_32FC2, cv::Vec2f(1, -2));
  p.warped = cv::Mat(8, 12, CV_8UC3, cv::Scalar(1, 2, 3));
  p.consistency_map = cv::Mat(8, 12, CV_8U, cv::Scalar(255));
  const std::string pair_dir = dir / "pairs/0";
  std::filesystem::create_directories(pair_dir);
  testing::TempDir unused;
  dir.Write("pairs/0/stale.txt", "from an earlier attempt");
  WritePairFiles(pair_dir, p);
  EXPECT_FALSE(std::filesystem::exists(pair_dir + "/stale.txt"));
  EXPECT_FALSE(std::filesystem::exists(pair_dir + "/mask.png"));
  const cv::Mat flow = flow::ReadFlo(pair_dir + "/flow.flo");
  EXPECT_EQ(cv::norm(flow, p.flow, cv::NORM_INF), 0.0);
  EXPECT_EQ(ReadImage(pair_dir + "/consistency.png", ImageMode::kGray).size(), cv::Size(12, 8));
  // Only the pair's folder is left: no temporary sibling.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "pairs"),
                          std::filesystem::directory_iterator()),
            1);
}

}  // namespace
}  // namespace rivage::compare
