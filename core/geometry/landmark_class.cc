#include "core/geometry/landmark_class.h"

#include "core/util/error.h"

namespace rivage {

const char* LandmarkClassName(LandmarkClass cls) {
  switch (cls) {
    case LandmarkClass::kShore:
      return "shore";
    case LandmarkClass::kWater:
      return "water";
    case LandmarkClass::kSky:
      return "sky";
    case LandmarkClass::kUnknown:
      break;
  }
  return "unknown";
}

std::optional<LandmarkClass> LandmarkClassFromName(std::string_view name) {
  for (LandmarkClass cls :
       {LandmarkClass::kUnknown, LandmarkClass::kShore, LandmarkClass::kWater, LandmarkClass::kSky})
    if (name == LandmarkClassName(cls)) return cls;
  return std::nullopt;
}

void LandmarkRule::Check() const {
  RIVAGE_CHECK(sky_distance_m > 0, "landmark rule: sky_distance_m must be > 0");
  RIVAGE_CHECK(sky_above_z > water_below_z,
               "landmark rule: sky_above_z must be above water_below_z");
}

LandmarkClass ClassifyLandmark(const Eigen::Vector3d& point, double camera_distance_m,
                               const LandmarkRule& rule) {
  if (point.z() < rule.water_below_z) return LandmarkClass::kWater;
  if (camera_distance_m > rule.sky_distance_m || point.z() > rule.sky_above_z)
    return LandmarkClass::kSky;
  return LandmarkClass::kShore;
}

}  // namespace rivage
