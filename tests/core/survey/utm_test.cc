#include "core/survey/utm.h"

#include <gtest/gtest.h>

namespace rivage {
namespace {

TEST(Utm, LakeSymphonyCentre) {
  // The dataset notes give the lake centre as (296919.5, 5442739.0) = 49.103938 N, 6.217547 E.
  double e = 0, n = 0;
  EXPECT_EQ(LatLonToUtm(49.103938, 6.217547, 0, &e, &n), 32);
  EXPECT_NEAR(e, 296919.5, 1.0);
  EXPECT_NEAR(n, 5442739.0, 1.0);
}

TEST(Utm, CentralMeridianAndSouthernHemisphere) {
  double e = 0, n = 0;
  LatLonToUtm(0.0, 9.0, 32, &e, &n);
  EXPECT_NEAR(e, 500000.0, 1e-6);
  EXPECT_NEAR(n, 0.0, 1e-6);
  LatLonToUtm(-33.8688, 151.2093, 0, &e, &n);  // Sydney, zone 56 S
  EXPECT_NEAR(e, 334369.0, 5.0);
  EXPECT_NEAR(n, 6250948.0, 5.0);
}

}  // namespace
}  // namespace rivage
