#pragma once

#include <optional>
#include <string_view>

#include <Eigen/Core>

namespace rivage {

// What a map point is: the one vocabulary of SLAM's shore map, its landmarks.csv, the SIFT
// Flow shore mask, the view set and the map view. kUnknown: not classified yet (a point from
// elsewhere); the rule below decides.
enum class LandmarkClass : uint8_t { kUnknown = 0, kShore = 1, kWater = 2, kSky = 3 };

// "unknown", "shore", "water", "sky" (the class column of landmarks.csv).
const char* LandmarkClassName(LandmarkClass cls);
// The inverse of LandmarkClassName; nullopt for any other text.
std::optional<LandmarkClass> LandmarkClassFromName(std::string_view name);

// The paper's rule (§6.2): "points with a negative elevation usually correspond to the water.
// Points far away usually correspond to the sky. The rest are interpreted as part of the
// lakeshore." Elevations are local z, the camera's height being 0 (the water lies ~0.9 m
// below it in the simulator; reflections mirror the shore below the water).
struct LandmarkRule {
  double water_below_z = -0.3;    // lower than this: water (a reflection, or the water itself)
  double sky_distance_m = 150.0;  // farther than this from the camera(s) that see it: sky
  double sky_above_z = 30.0;      // higher than this: sky (clouds, far skyline)
  void Check() const;
};

// Applies the rule to a point `camera_distance_m` from the camera that sees it (SLAM: the
// nearest camera that observed it; the shore mask: the frame's camera).
LandmarkClass ClassifyLandmark(const Eigen::Vector3d& point, double camera_distance_m,
                               const LandmarkRule& rule);

}  // namespace rivage
