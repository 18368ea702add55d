#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "core/geometry/camera_model.h"
#include "core/geometry/rigid3.h"

namespace rivage {

// What SLAM (or a user) says a landmark is. Unknown points go through the geometric filters.
enum class LandmarkClass : uint8_t { kUnknown = 0, kShore = 1, kWater = 2, kSky = 3 };

// The paper's shore mask (§6.2): landmarks projected as discs; points below the water plane
// (reflections, water) and far points (sky) are left out.
struct ShoreMaskOptions {
  double disc_radius_px = 28.0;   // the paper's best radius, in pixels of `camera`
  double water_z = 0.0;           // world elevation of the water plane; points below are water
  double max_distance_m = 150.0;  // farther from the camera = sky (the paper gives no number)
  void Check() const;
};

// An 8-bit mask of camera.width × camera.height, 255 = shore. classes: empty, or one per point
// (kWater and kSky points are dropped).
cv::Mat ShoreMaskFromLandmarks(const std::vector<Eigen::Vector3d>& points_in_world,
                               const std::vector<LandmarkClass>& classes,
                               const Rigid3d& world_from_camera, const CameraModel& camera,
                               const ShoreMaskOptions& options);

}  // namespace rivage
