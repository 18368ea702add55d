#include "core/geometry/symphony_pose.h"

#include <cmath>

namespace rivage {

Eigen::Matrix3d BoatFromCameraRotation(double pan, double tilt) {
  return RotX(tilt) * RotZ(-pan) * RotY(M_PI / 2) * RotZ(-M_PI / 2);
}

Rigid3d SymphonyWorldFromCamera(double x, double y, double theta, double pan, double tilt) {
  return Rigid3d(Eigen::Matrix3d(RotZ(theta) * BoatFromCameraRotation(pan, tilt)),
                 Eigen::Vector3d(x, y, 0.0));
}

Eigen::Vector3d SymphonyViewDirection(double theta, double pan, double tilt) {
  return RotZ(theta) * BoatFromCameraRotation(pan, tilt) * Eigen::Vector3d::UnitZ();
}

}  // namespace rivage
