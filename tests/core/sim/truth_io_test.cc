#include "core/sim/truth_io.h"

#include <gtest/gtest.h>

#include "core/geometry/symphony_pose.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "tests/core/sim/sim_test_util.h"

namespace rivage {
namespace {

std::string ErrorOf(const std::string& dir) {
  try {
    LoadSurveyTruth(dir);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

SurveyTruth Sample() {
  SurveyTruth t;
  for (int i = 0; i < 3; ++i) {
    TruthPose p;
    p.seq = 100 + 10 * i;
    p.t = 1402926435.25 + i;
    p.boat_x = 10.5 + i;
    p.boat_y = -3.25 * i;
    p.boat_yaw = 0.3 * i - 2.9;
    p.pan = i == 2 ? -kSymphonyPanStarboard : kSymphonyPanStarboard;
    p.tilt = kSymphonyTilt;
    p.world_from_camera = SymphonyWorldFromCamera(p.boat_x, p.boat_y, p.boat_yaw, p.pan, p.tilt);
    t.poses.push_back(p);
  }
  t.water_level_z = -0.512345;
  t.seed = 42;
  t.date = "2014-06-16";
  t.start_hour = 10.25;
  t.overcast = 0.75;
  t.image_scale = 0.5;
  t.changes.push_back({3, "new_object", Eigen::Vector3d(1.5, 2.5, -0.25), 2.5, 16247, true});
  return t;
}

TEST(TruthIo, RoundTrip) {
  const std::string dir = sim::testing::MakeTempDir();
  EXPECT_FALSE(HasSurveyTruth(dir));
  const SurveyTruth in = Sample();
  WriteSurveyTruth(dir, in);
  ASSERT_TRUE(HasSurveyTruth(dir));
  const SurveyTruth out = LoadSurveyTruth(dir);
  ASSERT_EQ(out.poses.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(out.poses[i].seq, in.poses[i].seq);
    EXPECT_NEAR(out.poses[i].t, in.poses[i].t, 1e-6);
    EXPECT_NEAR(out.poses[i].boat_yaw, in.poses[i].boat_yaw, 1e-9);
    EXPECT_NEAR(out.poses[i].pan, in.poses[i].pan, 1e-9);
    EXPECT_LT(
        (out.poses[i].world_from_camera.translation - in.poses[i].world_from_camera.translation)
            .norm(),
        1e-6);
    EXPECT_LT(out.poses[i].world_from_camera.rotation.angularDistance(
                  in.poses[i].world_from_camera.rotation),
              1e-8);
  }
  EXPECT_EQ(out.seed, 42u);
  EXPECT_EQ(out.date, "2014-06-16");
  EXPECT_NEAR(out.water_level_z, -0.512345, 1e-9);
  EXPECT_NEAR(out.start_hour, 10.25, 1e-9);
  EXPECT_NEAR(out.overcast, 0.75, 1e-9);
  EXPECT_NEAR(out.image_scale, 0.5, 1e-9);
  ASSERT_EQ(out.changes.size(), 1u);
  EXPECT_EQ(out.changes[0].kind, "new_object");
  EXPECT_EQ(out.changes[0].day, 16247);
  EXPECT_TRUE(out.changes[0].in_effect);
  EXPECT_EQ(out.FindSeq(110), 1);
  EXPECT_EQ(out.FindSeq(111), -1);

  std::vector<TruthPoint> points(2);
  points[1].seq = 110;
  points[1].pixel = {12, 36};
  points[1].point_in_world = {1.25, -2.5, 0.75};
  points[1].depth = 9.5;
  WriteTruthPoints(dir, points);
  const auto back = LoadTruthPoints(dir);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].seq, 110);
  EXPECT_NEAR((back[1].point_in_world - points[1].point_in_world).norm(), 0, 1e-4);
}

TEST(TruthIo, MalformedFilesNameFileAndLine) {
  const std::string dir = sim::testing::MakeTempDir();
  EXPECT_NE(ErrorOf(dir).find("poses.csv"), std::string::npos);
  WriteSurveyTruth(dir, Sample());
  const std::string poses = JoinPath(dir, "truth/poses.csv");
  const std::string good = ReadTextFile(poses);
  const std::string header = good.substr(0, good.find('\n') + 1);

  WriteTextFile(
      poses,
      header + "100,1.0,0,0,0,1,0,0,0,0,0,0,1.57,0.2\n100,abc,0,0,0,1,0,0,0,0,0,0,1.57,0.2\n");
  std::string e = ErrorOf(dir);
  EXPECT_NE(e.find("poses.csv:3"), std::string::npos) << e;
  EXPECT_NE(e.find("column 2 (t)"), std::string::npos) << e;

  WriteTextFile(poses, header + "100,1.0,0,0,0,1,0,0\n");
  e = ErrorOf(dir);
  EXPECT_NE(e.find("poses.csv:2"), std::string::npos) << e;
  EXPECT_NE(e.find("expected 14"), std::string::npos) << e;

  WriteTextFile(poses, header + "100,1.0,0,0,0,2,0,0,0,0,0,0,1.57,0.2\n");
  e = ErrorOf(dir);
  EXPECT_NE(e.find("quaternion"), std::string::npos) << e;

  WriteTextFile(poses, header);
  EXPECT_NE(ErrorOf(dir).find("no data rows"), std::string::npos);

  WriteTextFile(poses, good);
  WriteTextFile(JoinPath(dir, "truth/scene.txt"), "# comment\nwater_level_z high\n");
  e = ErrorOf(dir);
  EXPECT_NE(e.find("scene.txt:2"), std::string::npos) << e;
  EXPECT_NE(e.find("water_level_z"), std::string::npos) << e;
}

}  // namespace
}  // namespace rivage
