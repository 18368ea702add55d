#include "core/geometry/symphony_pose.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rivage {
namespace {

constexpr double kPan = kSymphonyPanStarboard;

// The boat's right (starboard) in ENU for a heading theta.
Eigen::Vector3d Starboard(double theta) { return {std::sin(theta), -std::cos(theta), 0.0}; }
Eigen::Vector3d Bow(double theta) { return {std::cos(theta), std::sin(theta), 0.0}; }

TEST(SymphonyPose, ZeroPanLooksAlongTheBow) {
  for (double theta : {0.0, 1.0, -2.5}) {
    EXPECT_TRUE(SymphonyViewDirection(theta, 0.0, 0.0).isApprox(Bow(theta), 1e-12));
  }
}

TEST(SymphonyPose, PositivePanLooksStarboardNegativePort) {
  for (double theta : {0.0, 0.7, -1.921033, 3.0}) {
    const Eigen::Vector3d right = SymphonyViewDirection(theta, kPan, 0.0);
    EXPECT_GT(right.dot(Starboard(theta)), 0.9999) << theta;
    const Eigen::Vector3d left = SymphonyViewDirection(theta, -kPan, 0.0);
    EXPECT_LT(left.dot(Starboard(theta)), -0.9999) << theta;
  }
}

TEST(SymphonyPose, TiltLowersTheStarboardView) {
  const Eigen::Vector3d d = SymphonyViewDirection(0.3, kPan, kSymphonyTilt);
  EXPECT_NEAR(d.z(), -std::sin(kSymphonyTilt), 1e-6);
  EXPECT_GT(d.dot(Starboard(0.3)), 0.97);
}

TEST(SymphonyPose, ImageAxesAreUprightAndRightHanded) {
  // Looking starboard, the image's x axis (right) points astern and y (down) points down.
  const double theta = 0.0;
  const Rigid3d world_from_camera = SymphonyWorldFromCamera(5.0, -2.0, theta, M_PI / 2, 0.0);
  const Eigen::Matrix3d r = world_from_camera.RotationMatrix();
  EXPECT_TRUE(r.col(0).isApprox(-Bow(theta), 1e-6));
  EXPECT_TRUE(r.col(1).isApprox(Eigen::Vector3d(0, 0, -1), 1e-6));
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(world_from_camera.translation.isApprox(Eigen::Vector3d(5, -2, 0)));
}

TEST(SymphonyPose, PointOnTheStarboardShoreProjectsAtTheImageCentre) {
  // A point 10 m to starboard of a boat heading north (+y), on the camera's axis.
  const double theta = M_PI / 2;
  const Rigid3d world_from_camera = SymphonyWorldFromCamera(0, 0, theta, M_PI / 2, kSymphonyTilt);
  const Eigen::Vector3d point_in_world(10.0 * std::cos(kSymphonyTilt), 0.0,
                                       -10.0 * std::sin(kSymphonyTilt));
  const Eigen::Vector3d point_in_camera = world_from_camera.Inverse() * point_in_world;
  EXPECT_NEAR(point_in_camera.x(), 0.0, 1e-9);
  EXPECT_NEAR(point_in_camera.y(), 0.0, 1e-9);
  EXPECT_NEAR(point_in_camera.z(), 10.0, 1e-9);
}

}  // namespace
}  // namespace rivage
