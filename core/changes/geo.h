#pragma once

#include <memory>

#include <Eigen/Core>

#include "core/survey/survey.h"

namespace rivage::changes {

// Local metric coordinates of a survey (east, north from its GeoOrigin) to WGS84 through
// PROJ (UTM zone of the origin -> EPSG:4326). One converter per thread: PROJ objects are not
// shared between threads.
class LocalToWgs84 {
 public:
  explicit LocalToWgs84(const GeoOrigin& origin);  // throws rivage::Error when PROJ fails
  ~LocalToWgs84();
  LocalToWgs84(const LocalToWgs84&) = delete;
  LocalToWgs84& operator=(const LocalToWgs84&) = delete;

  // (longitude, latitude) in degrees.
  Eigen::Vector2d LonLat(double x, double y) const;

 private:
  struct State;
  std::unique_ptr<State> state_;
  GeoOrigin origin_;
};

}  // namespace rivage::changes
