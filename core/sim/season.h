#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace rivage::sim {

// Everything about the world's look that depends on the date, the time of day and the
// weather (docs/simulator.md, "Seasons"). Geometry that persists (trunks, rocks, buildings,
// the shoreline) does not depend on it; leaves, colours, water level, sun and sky do.
struct Appearance {
  long day = 0;                 // days since 1970-01-01
  int day_of_year = 0;          // 0 = 1 January
  double hour = 12.0;           // local solar time, hours
  double foliage = 1.0;         // deciduous leaf cover: 0 bare (winter) .. 1 full (summer)
  double autumn = 0.0;          // 0 green .. 1 full autumn colour
  double blossom = 0.0;         // 0 .. 1 spring blossom on flowering trees and shrubs
  double water_level_z = -0.9;  // water surface in the local frame (camera at z = 0)
  double overcast = 0.0;        // 0 clear sky .. 1 overcast (no direct sun, no glare)
  Eigen::Vector3d sun_direction{0, 0, 1};  // unit vector towards the sun, ENU
  Eigen::Vector3d sun_colour{1, 1, 1};     // direct light (linear RGB)
  Eigen::Vector3d ambient{0.3, 0.3, 0.3};  // sky light
  Eigen::Vector3d sky_zenith{0.2, 0.35, 0.7};
  Eigen::Vector3d sky_horizon{0.6, 0.7, 0.85};
  Eigen::Vector3d grass{0.2, 0.35, 0.1};
  Eigen::Vector3d leaves{0.15, 0.3, 0.08};
  double cloud_cover = 0.3;   // fraction of the sky with clouds
  uint64_t weather_seed = 0;  // cloud pattern
};

// Water level of the lake through the year: highest in July (paper §5.4, §6.5).
double SeasonalWaterLevel(int day_of_year);
// Sun direction (ENU, unit) at the lake (49.1 N) for a day of year and local solar time.
Eigen::Vector3d SunDirection(int day_of_year, double hour);

// The appearance of the lake on a day (days since 1970-01-01) at a local solar hour with
// the given overcast (0..1). `seed` varies the clouds.
Appearance MakeAppearance(uint64_t seed, long day, double hour, double overcast);

}  // namespace rivage::sim
