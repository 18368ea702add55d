#include "core/flow/shore_mask.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

namespace rivage::flow {

void ShoreMaskOptions::Check() const {
  RIVAGE_CHECK(disc_radius_px > 0, "shore mask: disc_radius_px must be > 0");
  landmarks.Check();
}

cv::Mat ShoreMaskFromLandmarks(const std::vector<Eigen::Vector3d>& points_in_world,
                               const std::vector<LandmarkClass>& classes,
                               const Rigid3d& world_from_camera, const CameraModel& camera,
                               const ShoreMaskOptions& options) {
  options.Check();
  RIVAGE_CHECK(classes.empty() || classes.size() == points_in_world.size(),
               "shore mask: " + std::to_string(classes.size()) + " classes for " +
                   std::to_string(points_in_world.size()) + " points");
  RIVAGE_CHECK(camera.width > 0 && camera.height > 0, "shore mask: camera has no image size");
  cv::Mat mask = cv::Mat::zeros(camera.height, camera.width, CV_8U);
  const Rigid3d camera_from_world = world_from_camera.Inverse();
  const int radius = static_cast<int>(std::lround(options.disc_radius_px));
  for (size_t i = 0; i < points_in_world.size(); ++i) {
    const Eigen::Vector3d& point_in_world = points_in_world[i];
    const Eigen::Vector3d point_in_camera = camera_from_world * point_in_world;
    // A class SLAM gave wins, but the rule also holds from this camera: a shore point
    // farther than sky_distance_m from it is background here.
    const LandmarkClass cls = classes.empty() ? LandmarkClass::kUnknown : classes[i];
    if (cls != LandmarkClass::kUnknown && cls != LandmarkClass::kShore) continue;
    if (ClassifyLandmark(point_in_world, point_in_camera.norm(), options.landmarks) !=
        LandmarkClass::kShore)
      continue;
    Eigen::Vector2d pixel;
    if (!camera.Project(point_in_camera, &pixel)) continue;
    if (!camera.InImage(pixel, -options.disc_radius_px)) continue;  // a disc may still overlap
    cv::circle(mask,
               cv::Point(static_cast<int>(std::lround(pixel.x())),
                         static_cast<int>(std::lround(pixel.y()))),
               radius, cv::Scalar(255), cv::FILLED, cv::LINE_8);
  }
  return mask;
}

}  // namespace rivage::flow
