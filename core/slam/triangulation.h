#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/geometry/camera_model.h"
#include "core/geometry/rigid3.h"
#include "core/slam/slam_options.h"
#include "core/slam/slam_types.h"

namespace rivage::slam {

// Reprojection error (px) of a world point in one camera; +infinity when it does not project
// (behind the camera or far outside the field of view).
double ReprojectionErrorPx(const CameraModel& camera, const Rigid3d& world_from_camera,
                           const Eigen::Vector3d& point_in_world, const Eigen::Vector2d& pixel);

// Triangulates a landmark from its pixels in known cameras (the point nearest to all rays in
// the least-squares sense, then options.triangulation_iterations damped Gauss-Newton steps on
// the reprojection error: the midpoint weighs each ray by its length, so a far observation
// counts more than a near one) and says whether it is usable: enough observations, parallax of
// at least min_parallax_deg between two rays, in front of every camera between min_depth_m
// and max_depth_m, and a mean reprojection error at most max_error_px. `point` is set
// whenever the rays are not all parallel.
LandmarkStatus TriangulateLandmark(const CameraModel& camera,
                                   const std::vector<Rigid3d>& world_from_cameras,
                                   const std::vector<Eigen::Vector2d>& pixels,
                                   const SlamOptions& options, double max_error_px,
                                   Eigen::Vector3d* point);

// The same checks for a landmark whose position is already estimated (after optimisation).
LandmarkStatus CheckLandmark(const CameraModel& camera,
                             const std::vector<Rigid3d>& world_from_cameras,
                             const std::vector<Eigen::Vector2d>& pixels, const SlamOptions& options,
                             double max_error_px, const Eigen::Vector3d& point);

}  // namespace rivage::slam
