#include "core/geometry/camera_model.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace rivage
