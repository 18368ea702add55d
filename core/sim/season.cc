#include "core/sim/season.h"

#include <algorithm>
#include <cmath>

#include "core/sim/random.h"
#include "core/survey/survey.h"

namespace rivage::sim {
namespace {

constexpr double kLatitude = 49.1 * M_PI / 180.0;

double SmoothStep(double a, double b, double x) {
  const double t = std::clamp((x - a) / (b - a), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

Eigen::Vector3d Mix(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) {
  return a + (b - a) * t;
}

// Day of year (0 = 1 January) of a day since 1970-01-01 (Hinnant's civil_from_days).
int DayOfYear(long days) {
  const long z = days + 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const long doe = z - era * 146097;
  const long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const long doy_march = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const long mp = (5 * doy_march + 2) / 153;
  const long month = mp < 10 ? mp + 3 : mp - 9;
  const int year = static_cast<int>(yoe + era * 400 + (month <= 2));
  return static_cast<int>(days - Date{year, 1, 1}.DaysSinceEpoch());
}

}  // namespace

double SeasonalWaterLevel(int day_of_year) {
  return -0.9 + 0.15 * std::cos(2.0 * M_PI * (day_of_year - 196) / 365.0);
}

Eigen::Vector3d SunDirection(int day_of_year, double hour) {
  const double decl = -23.44 * M_PI / 180.0 * std::cos(2.0 * M_PI * (day_of_year + 10) / 365.0);
  const double h = (hour - 12.0) * 15.0 * M_PI / 180.0;
  const double sin_el =
      std::sin(kLatitude) * std::sin(decl) + std::cos(kLatitude) * std::cos(decl) * std::cos(h);
  const double el = std::asin(std::clamp(sin_el, -1.0, 1.0));
  // Azimuth from north, clockwise.
  const double az = std::atan2(
      -std::sin(h), std::tan(decl) * std::cos(kLatitude) - std::sin(kLatitude) * std::cos(h));
  return Eigen::Vector3d(std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el))
      .normalized();
}

Appearance MakeAppearance(uint64_t seed, long day, double hour, double overcast) {
  Appearance a;
  a.day = day;
  a.day_of_year = DayOfYear(day);
  a.hour = hour;
  a.overcast = std::clamp(overcast, 0.0, 1.0);
  const double d = a.day_of_year;

  // Leaves come out in April-May and fall in October-November.
  a.foliage = SmoothStep(95, 140, d) * (1.0 - SmoothStep(285, 325, d));
  a.autumn = SmoothStep(255, 300, d);
  a.blossom = std::exp(-0.5 * std::pow((d - 115) / 12.0, 2));
  a.water_level_z = SeasonalWaterLevel(a.day_of_year);

  const Eigen::Vector3d spring_leaf(0.30, 0.52, 0.10), summer_leaf(0.13, 0.28, 0.06);
  a.leaves = Mix(spring_leaf, summer_leaf, SmoothStep(120, 180, d));
  // Grass: dull olive in winter, fresh in spring, drier in late summer, brown in autumn.
  const Eigen::Vector3d winter_grass(0.22, 0.22, 0.11), spring_grass(0.16, 0.36, 0.07),
      summer_grass(0.26, 0.33, 0.09), autumn_grass(0.28, 0.24, 0.10);
  if (d < 100 || d >= 330)
    a.grass = winter_grass;
  else if (d < 160)
    a.grass = Mix(winter_grass, spring_grass, SmoothStep(100, 130, d));
  else if (d < 250)
    a.grass = Mix(spring_grass, summer_grass, SmoothStep(160, 230, d));
  else
    a.grass = Mix(summer_grass, autumn_grass, SmoothStep(250, 300, d)) *
                  (1.0 - 0.2 * SmoothStep(300, 330, d)) +
              winter_grass * 0.2 * SmoothStep(300, 330, d);

  a.sun_direction = SunDirection(a.day_of_year, hour);
  const double el = std::max(0.02, a.sun_direction.z());
  // Lower sun: weaker and warmer light.
  const double strength = (1.0 - 0.85 * a.overcast) * std::clamp(0.5 + 1.2 * el, 0.4, 1.25);
  a.sun_colour = Eigen::Vector3d(1.0, 0.93 + 0.05 * el, 0.82 + 0.15 * el) * strength * 1.15;
  a.ambient =
      Mix(Eigen::Vector3d(0.30, 0.34, 0.42), Eigen::Vector3d(0.62, 0.63, 0.65), a.overcast) *
      std::clamp(0.6 + el, 0.6, 1.1);
  a.sky_zenith =
      Mix(Eigen::Vector3d(0.16, 0.32, 0.72), Eigen::Vector3d(0.62, 0.64, 0.68), a.overcast);
  a.sky_horizon =
      Mix(Eigen::Vector3d(0.62, 0.72, 0.86), Eigen::Vector3d(0.80, 0.81, 0.83), a.overcast);
  a.cloud_cover = 0.15 + 0.6 * a.overcast;
  a.weather_seed = HashCombine(seed, static_cast<uint64_t>(day) * 977 + 13);
  return a;
}

}  // namespace rivage::sim
