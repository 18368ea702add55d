#include "core/slam/triangulation.h"

#include <gtest/gtest.h>

#include "core/geometry/symphony_pose.h"

namespace rivage {
namespace {

std::vector<Rigid3d> CamerasAlongX(int n, double spacing) {
  std::vector<Rigid3d> cameras;
  for (int i = 0; i < n; ++i) {
    cameras.push_back(SymphonyWorldFromCamera(i * spacing, 0.0, 0.0, kSymphonyPanStarboard, kSymphonyTilt));
  }
  return cameras;
}

std::vector<Eigen::Vector2d> Project(const CameraModel& camera, const std::vector<Rigid3d>& cameras,
                                     const Eigen::Vector3d& point) {
  std::vector<Eigen::Vector2d> pixels;
  for (const Rigid3d& c : cameras) {
    Eigen::Vector2d p;
    EXPECT_TRUE(camera.Project(c.Inverse() * point, &p));
    pixels.push_back(p);
  }
  return pixels;
}

TEST(Triangulation, RecoversAPointFromExactViews) {
  const CameraModel camera;
  const auto cameras = CamerasAlongX(6, 0.4);
  const Eigen::Vector3d truth(1.5, -11.0, 1.2);  // starboard of a boat heading east
  Eigen::Vector3d point;
  EXPECT_EQ(TriangulateLandmark(camera, cameras, Project(camera, cameras, truth), SlamOptions(), 1.0, &point),
            LandmarkStatus::kValid);
  EXPECT_LT((point - truth).norm(), 1e-6);
}

TEST(Triangulation, FlagsDegenerateLandmarks) {
  const CameraModel camera;
  const SlamOptions options;
  Eigen::Vector3d point;
  // Too short a track.
  auto cameras = CamerasAlongX(2, 0.4);
  EXPECT_EQ(TriangulateLandmark(camera, cameras, Project(camera, cameras, {0.4, -10, 1}), options, 5, &point),
            LandmarkStatus::kShortTrack);
  // A far point seen over 1.2 m: well under a degree of parallax.
  cameras = CamerasAlongX(4, 0.4);
  EXPECT_EQ(TriangulateLandmark(camera, cameras, Project(camera, cameras, {0.6, -400, 30}), options, 5, &point),
            LandmarkStatus::kLowParallax);
  // Pixels that do not belong together: a large error.
  auto pixels = Project(camera, cameras, {0.6, -10, 1});
  pixels[1].x() += 40;
  pixels[2].y() -= 40;
  EXPECT_EQ(TriangulateLandmark(camera, cameras, pixels, options, 5, &point), LandmarkStatus::kLargeError);
  // A landmark estimate behind the cameras.
  EXPECT_EQ(CheckLandmark(camera, cameras, Project(camera, cameras, {0.6, -10, 1}), options, 5, {0.6, 10, 1}),
            LandmarkStatus::kBehindCamera);
}

}  // namespace
}  // namespace rivage
