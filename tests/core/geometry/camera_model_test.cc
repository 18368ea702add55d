#include "core/geometry/camera_model.h"

#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

namespace rivage {
namespace {

TEST(CameraModel, ProjectUnprojectRoundTripOverTheImage) {
  const CameraModel camera = CameraModel::SymphonyAxis();
  for (double u = 0; u < camera.width; u += 50) {
    for (double v = 0; v < camera.height; v += 40) {
      const Eigen::Vector3d ray = camera.Unproject({u, v});
      Eigen::Vector2d back;
      ASSERT_TRUE(camera.Project(3.7 * ray, &back));
      EXPECT_NEAR(back.x(), u, 1e-6) << u << "," << v;
      EXPECT_NEAR(back.y(), v, 1e-6) << u << "," << v;
    }
  }
}

TEST(CameraModel, PrincipalPointAndDistortionDirection) {
  const CameraModel camera = CameraModel::SymphonyAxis();
  Eigen::Vector2d pixel;
  ASSERT_TRUE(camera.Project({0, 0, 1}, &pixel));
  EXPECT_NEAR(pixel.x(), camera.cx, 1e-9);
  EXPECT_NEAR(pixel.y(), camera.cy, 1e-9);
  // Barrel distortion (k1 < 0): an off-axis point lands closer to the centre than pinhole.
  ASSERT_TRUE(camera.Project({0.4, 0, 1}, &pixel));
  EXPECT_LT(pixel.x(), camera.cx + 0.4 * camera.fx);
  EXPECT_GT(pixel.x(), camera.cx + 0.3 * camera.fx);
}

TEST(CameraModel, RefusesPointsBehind) {
  Eigen::Vector2d pixel;
  EXPECT_FALSE(CameraModel::SymphonyAxis().Project({0, 0, -1}, &pixel));
}

TEST(CameraModel, ScaledCameraProjectsToScaledPixels) {
  const CameraModel full = CameraModel::SymphonyAxis();
  const CameraModel half = full.Scaled(0.5);
  EXPECT_EQ(half.width, 352);
  EXPECT_EQ(half.height, 240);
  const Eigen::Vector3d p(0.3, -0.2, 1.0);
  Eigen::Vector2d a, b;
  ASSERT_TRUE(full.Project(p, &a));
  ASSERT_TRUE(half.Project(p, &b));
  // Pixel centres at integers: the half-size pixel of full-size c is (c + 0.5) / 2 - 0.5.
  EXPECT_NEAR(b.x(), (a.x() + 0.5) * 0.5 - 0.5, 1e-9);
  EXPECT_NEAR(b.y(), (a.y() + 0.5) * 0.5 - 0.5, 1e-9);
}

// The independent truth: OpenCV's own plumb-bob model (cv::projectPoints, cv::undistortPoints)
// with the same intrinsics and distortion, over points spread across the whole image.
TEST(CameraModel, AgreesWithOpenCvProjectPointsAndUndistortPoints) {
  CameraModel camera = CameraModel::SymphonyAxis();
  camera.k3 = 0.02;  // exercise every coefficient, not only the Axis's (k3 = 0)
  const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
  const std::vector<double> dist = {camera.k1, camera.k2, camera.p1, camera.p2, camera.k3};
  std::vector<cv::Point3d> points;
  for (double x = -0.45; x <= 0.45; x += 0.05)
    for (double y = -0.33; y <= 0.33; y += 0.06) points.emplace_back(2.5 * x, 2.5 * y, 2.5);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, dist, expected);
  for (size_t i = 0; i < points.size(); ++i) {
    Eigen::Vector2d pixel;
    ASSERT_TRUE(camera.Project({points[i].x, points[i].y, points[i].z}, &pixel));
    EXPECT_NEAR(pixel.x(), expected[i].x, 1e-6) << points[i];
    EXPECT_NEAR(pixel.y(), expected[i].y, 1e-6) << points[i];
  }
  // Unproject against cv::undistortPoints (iterative; its default of 5 iterations is loose at
  // the corners, so give it enough to converge).
  std::vector<cv::Point2d> normalized;
  cv::undistortPoints(
      expected, normalized, k, dist, cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-14));
  for (size_t i = 0; i < expected.size(); ++i) {
    const Eigen::Vector3d ray = camera.Unproject({expected[i].x, expected[i].y});
    EXPECT_NEAR(ray.z(), 1.0, 1e-12);
    EXPECT_NEAR(ray.x(), normalized[i].x, 1e-6) << expected[i];
    EXPECT_NEAR(ray.y(), normalized[i].y, 1e-6) << expected[i];
    EXPECT_NEAR(ray.x(), points[i].x / points[i].z, 1e-6);
  }
}

}  // namespace
}  // namespace rivage
