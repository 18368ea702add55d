#include "core/flow/shore_mask.h"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "core/util/error.h"

namespace rivage {
namespace {

// A camera at 1 m above the water looking along world +x, without distortion.
struct Rig {
  CameraModel camera;
  Rigid3d world_from_camera;
  Rig() {
    camera.width = 320;
    camera.height = 240;
    camera.fx = camera.fy = 300;
    camera.cx = 160;
    camera.cy = 120;
    camera.k1 = camera.k2 = camera.p1 = camera.p2 = camera.k3 = 0;
    Eigen::Matrix3d r;  // columns: camera x (right) = −y, camera y (down) = −z, camera z = +x
    r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    world_from_camera = Rigid3d(r, Eigen::Vector3d(0, 0, 1));
  }
};

TEST(ShoreMask, DrawsDiscsOfShorePointsOnly) {
  const Rig rig;
  const std::vector<Eigen::Vector3d> points = {
      {30, 0, 1},     // shore, straight ahead: image centre (160, 120)
      {30, 10, 2},    // shore, to the left and above
      {30, -10, -1},  // below the water plane: a reflection
      {900, 0, 30},   // far away: sky
      {30, -5, 1},    // classified as water by SLAM
  };
  const std::vector<LandmarkClass> classes = {LandmarkClass::kShore, LandmarkClass::kUnknown,
                                              LandmarkClass::kUnknown, LandmarkClass::kUnknown,
                                              LandmarkClass::kWater};
  const cv::Mat mask = flow::ShoreMaskFromLandmarks(points, classes, rig.world_from_camera,
                                                    rig.camera, flow::ShoreMaskOptions());
  ASSERT_EQ(mask.size(), cv::Size(320, 240));
  EXPECT_EQ(mask.at<uint8_t>(120, 160), 255);
  EXPECT_EQ(mask.at<uint8_t>(120, 160 + 27), 255);  // inside the 28 px disc
  EXPECT_EQ(mask.at<uint8_t>(120, 160 + 31), 0);    // outside it
  EXPECT_EQ(mask.at<uint8_t>(110, 60), 255);        // second point: (160 − 100, 120 − 10)
  EXPECT_EQ(mask.at<uint8_t>(130, 260), 0);         // reflection left out
  EXPECT_EQ(mask.at<uint8_t>(120, 210), 0);         // water-classified point left out
  // The far point would land near (160, 110): covered by the first disc anyway, so check
  // the count of set pixels equals two discs.
  EXPECT_NEAR(cv::countNonZero(mask), 2 * 3.14159 * 28 * 28, 200);
}

TEST(ShoreMask, ChecksItsInput) {
  const Rig rig;
  EXPECT_THROW(
      flow::ShoreMaskFromLandmarks({{30, 0, 1}}, {LandmarkClass::kShore, LandmarkClass::kShore},
                                   rig.world_from_camera, rig.camera, flow::ShoreMaskOptions()),
      Error);
  flow::ShoreMaskOptions bad;
  bad.disc_radius_px = 0;
  EXPECT_THROW(bad.Check(), Error);
  // Points behind the camera draw nothing.
  const cv::Mat mask = flow::ShoreMaskFromLandmarks({{-30, 0, 1}}, {}, rig.world_from_camera,
                                                    rig.camera, flow::ShoreMaskOptions());
  EXPECT_EQ(cv::countNonZero(mask), 0);
}

TEST(ShoreMask, AppliesTheOneLandmarkRuleFromThisCamera) {
  const Rig rig;  // the camera at z = 1
  // SLAM's rule: the bank just above z = -0.3 is shore, below it water; from this camera a
  // shore point beyond 150 m is background, whatever SLAM said.
  const auto drawn = [&](const Eigen::Vector3d& p, LandmarkClass cls) {
    return cv::countNonZero(flow::ShoreMaskFromLandmarks({p}, {cls}, rig.world_from_camera,
                                                         rig.camera, flow::ShoreMaskOptions())) > 0;
  };
  EXPECT_TRUE(drawn({30, 0, -0.2}, LandmarkClass::kUnknown));
  EXPECT_FALSE(drawn({30, 0, -0.4}, LandmarkClass::kUnknown));
  EXPECT_FALSE(drawn({30, 0, -0.4}, LandmarkClass::kShore));
  EXPECT_TRUE(drawn({140, 0, 1}, LandmarkClass::kShore));
  EXPECT_FALSE(drawn({160, 0, 1}, LandmarkClass::kShore));
  EXPECT_FALSE(drawn({30, 0, 1}, LandmarkClass::kSky));
  flow::ShoreMaskOptions level;
  level.landmarks.water_below_z = -0.9;  // the simulator's true water level
  EXPECT_GT(cv::countNonZero(flow::ShoreMaskFromLandmarks(
                {{30, 0, -0.4}}, {}, rig.world_from_camera, rig.camera, level)),
            0);
}

}  // namespace
}  // namespace rivage
