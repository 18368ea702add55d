#include "core/changes/geo.h"

#include <gtest/gtest.h>

#include "core/geometry/symphony_pose.h"
#include "core/survey/utm.h"
#include "core/util/error.h"

namespace rivage {
namespace {

TEST(Geo, LocalMetresGoBackToTheLatLonTheyCameFrom) {
  GeoOrigin origin{32, true, kSymphonyOriginEasting, kSymphonyOriginNorthing};
  const changes::LocalToWgs84 geo(origin);
  // Lake Symphony, Metz.
  for (const auto& [lat, lon] : {std::pair{49.1039, 6.2175}, std::pair{49.1010, 6.2140}}) {
    double e, n;
    LatLonToUtm(lat, lon, 32, &e, &n);
    const Eigen::Vector2d lon_lat = geo.LonLat(e - origin.easting, n - origin.northing);
    EXPECT_NEAR(lon_lat.x(), lon, 1e-8);
    EXPECT_NEAR(lon_lat.y(), lat, 1e-8);
  }
}

TEST(Geo, SouthernZonesAndBadZones) {
  double e, n;
  const int zone = LatLonToUtm(-33.9, 18.4, 0, &e, &n);  // Cape Town: 34 S
  const changes::LocalToWgs84 geo(GeoOrigin{zone, false, e - 100, n - 50});
  const Eigen::Vector2d lon_lat = geo.LonLat(100, 50);
  EXPECT_NEAR(lon_lat.x(), 18.4, 1e-8);
  EXPECT_NEAR(lon_lat.y(), -33.9, 1e-8);
  EXPECT_THROW(changes::LocalToWgs84 bad(GeoOrigin{61, true, 0, 0}), Error);
}

}  // namespace
}  // namespace rivage
