#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "core/geometry/camera_model.h"
#include "core/geometry/landmark_class.h"
#include "core/geometry/rigid3.h"

namespace rivage::flow {

// The paper's shore mask (§6.2): the shore landmarks projected as discs.
struct ShoreMaskOptions {
  double disc_radius_px = 28.0;  // the paper's best radius, in pixels of `camera`
  // Water below the water plane (reflections), sky far from this camera: the same rule as
  // SLAM's shore map, applied from this camera to every point (classified or not).
  LandmarkRule landmarks;
  void Check() const;
};

// An 8-bit mask of camera.width × camera.height, 255 = shore. classes: empty (all unknown), or
// one per point; a point is drawn when its class is kShore or kUnknown and the rule, seen
// from this camera, makes it shore.
cv::Mat ShoreMaskFromLandmarks(const std::vector<Eigen::Vector3d>& points_in_world,
                               const std::vector<LandmarkClass>& classes,
                               const Rigid3d& world_from_camera, const CameraModel& camera,
                               const ShoreMaskOptions& options);

}  // namespace rivage::flow
