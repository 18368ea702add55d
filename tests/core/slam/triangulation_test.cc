#include "core/slam/triangulation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/geometry/symphony_pose.h"

namespace rivage {
namespace {

std::vector<Rigid3d> CamerasAlongX(int n, double spacing) {
  std::vector<Rigid3d> cameras;
  for (int i = 0; i < n; ++i) {
    cameras.push_back(
        SymphonyWorldFromCamera(i * spacing, 0.0, 0.0, kSymphonyPanStarboard, kSymphonyTilt));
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
  EXPECT_EQ(slam::TriangulateLandmark(camera, cameras, Project(camera, cameras, truth),
                                      slam::SlamOptions(), 1.0, &point),
            slam::LandmarkStatus::kValid);
  EXPECT_LT((point - truth).norm(), 1e-6);
}

double RmsErrorPx(const CameraModel& camera, const std::vector<Rigid3d>& cameras,
                  const std::vector<Eigen::Vector2d>& pixels, const Eigen::Vector3d& point) {
  double sum = 0.0;
  for (size_t i = 0; i < cameras.size(); ++i)
    sum += std::pow(slam::ReprojectionErrorPx(camera, cameras[i], point, pixels[i]), 2);
  return std::sqrt(sum / cameras.size());
}

TEST(Triangulation, RefinesTheMidpointByReprojectionError) {
  // Noisy sensor poses (the "before" of Fig. 7): headings off by up to 2 degrees, positions
  // by decimetres. The point nearest the rays is not the one that fits the pixels best.
  const CameraModel camera;
  std::vector<Rigid3d> cameras;
  const double yaw_error_deg[] = {0.0, 2.0, -1.5, 1.0, -2.0, 0.5};
  for (int i = 0; i < 6; ++i) {
    cameras.push_back(SymphonyWorldFromCamera(i * 1.2 + 0.2 * (i % 2), 0.3 * (i % 3),
                                              yaw_error_deg[i] * M_PI / 180, kSymphonyPanStarboard,
                                              kSymphonyTilt));
  }
  const auto exact = CamerasAlongX(6, 1.2);
  const auto pixels = Project(camera, exact, {3.0, -14.0, 2.0});
  slam::SlamOptions midpoint_only;
  midpoint_only.triangulation_iterations = 0;
  Eigen::Vector3d midpoint, refined;
  slam::TriangulateLandmark(camera, cameras, pixels, midpoint_only, 1e9, &midpoint);
  slam::TriangulateLandmark(camera, cameras, pixels, slam::SlamOptions(), 1e9, &refined);
  const double before = RmsErrorPx(camera, cameras, pixels, midpoint);
  const double after = RmsErrorPx(camera, cameras, pixels, refined);
  EXPECT_GT(before, 5.0);
  EXPECT_LT(after, before);
  // The refined point is a minimum: small moves only raise the squared error.
  auto squared = [&](const Eigen::Vector3d& x) {
    double sum = 0.0;
    for (size_t i = 0; i < cameras.size(); ++i)
      sum += std::pow(slam::ReprojectionErrorPx(camera, cameras[i], x, pixels[i]), 2);
    return sum;
  };
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step[k] = 0.01;
    EXPECT_GT(squared(refined + step), squared(refined) - 1e-6);
    EXPECT_GT(squared(refined - step), squared(refined) - 1e-6);
  }
}

TEST(Triangulation, FlagsDegenerateLandmarks) {
  const CameraModel camera;
  const slam::SlamOptions options;
  Eigen::Vector3d point;
  // Too short a track.
  auto cameras = CamerasAlongX(2, 0.4);
  EXPECT_EQ(slam::TriangulateLandmark(camera, cameras, Project(camera, cameras, {0.4, -10, 1}),
                                      options, 5, &point),
            slam::LandmarkStatus::kShortTrack);
  // A far point seen over 1.2 m: well under a degree of parallax.
  cameras = CamerasAlongX(4, 0.4);
  EXPECT_EQ(slam::TriangulateLandmark(camera, cameras, Project(camera, cameras, {0.6, -400, 30}),
                                      options, 5, &point),
            slam::LandmarkStatus::kLowParallax);
  // Pixels that do not belong together: a large error.
  auto pixels = Project(camera, cameras, {0.6, -10, 1});
  pixels[1].x() += 40;
  pixels[2].y() -= 40;
  EXPECT_EQ(slam::TriangulateLandmark(camera, cameras, pixels, options, 5, &point),
            slam::LandmarkStatus::kLargeError);
  // A landmark estimate behind the cameras.
  EXPECT_EQ(slam::CheckLandmark(camera, cameras, Project(camera, cameras, {0.6, -10, 1}), options,
                                5, {0.6, 10, 1}),
            slam::LandmarkStatus::kBehindCamera);
}

}  // namespace
}  // namespace rivage
