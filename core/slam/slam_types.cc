#include "core/slam/slam_types.h"

#include "core/geometry/symphony_pose.h"

namespace rivage::slam {

Eigen::Matrix3d WorldFromBoatRotation(double roll, double pitch, double yaw) {
  return RotZ(yaw) * RotY(pitch) * RotX(roll);
}

Rigid3d WorldFromBoat(const BoatState& s) {
  return Rigid3d(Eigen::Matrix3d(WorldFromBoatRotation(s.pose[3], s.pose[4], s.pose[5])),
                 Eigen::Vector3d(s.pose[0], s.pose[1], s.pose[2]));
}

Rigid3d WorldFromCamera(const BoatState& s, double pan, double tilt) {
  return WorldFromBoat(s) * Rigid3d(BoatFromCameraRotation(pan, tilt), Eigen::Vector3d::Zero());
}

const char* LandmarkStatusName(LandmarkStatus status) {
  switch (status) {
    case LandmarkStatus::kValid:
      return "valid";
    case LandmarkStatus::kShortTrack:
      return "short_track";
    case LandmarkStatus::kLowParallax:
      return "low_parallax";
    case LandmarkStatus::kBehindCamera:
      return "behind_camera";
    case LandmarkStatus::kLargeError:
      return "large_error";
  }
  return "unknown";
}

}  // namespace rivage::slam
