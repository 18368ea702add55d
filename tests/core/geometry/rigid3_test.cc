#include "core/geometry/rigid3.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rivage {
namespace {

TEST(Rigid3d, InverseAndComposition) {
  const Rigid3d b_from_a(Eigen::Matrix3d(RotZ(0.3) * RotX(-0.2)), Eigen::Vector3d(1, 2, 3));
  const Rigid3d c_from_b(Eigen::Matrix3d(RotY(1.1)), Eigen::Vector3d(-4, 0, 0.5));
  const Eigen::Vector3d point_in_a(0.5, -1, 2);
  const Eigen::Vector3d point_in_c = c_from_b * (b_from_a * point_in_a);
  EXPECT_TRUE(((c_from_b * b_from_a) * point_in_a).isApprox(point_in_c, 1e-12));
  EXPECT_TRUE((b_from_a.Inverse() * (b_from_a * point_in_a)).isApprox(point_in_a, 1e-12));
}

TEST(WrapAngle, IntoHalfOpenInterval) {
  EXPECT_NEAR(WrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5 - 4 * M_PI), 0.5, 1e-12);
}

}  // namespace
}  // namespace rivage
