#pragma once

#include <Eigen/Core>

#include "core/geometry/rigid3.h"

namespace rivage {

// The pose convention of the Symphony Lake Dataset, derived from its authors' tools and
// checked against the data (docs/data-formats.md, tests/core/geometry):
//
//   world_from_camera.R = Rz(theta) · Rx(tilt) · Rz(-pan) · Ry(pi/2) · Rz(-pi/2)
//   world_from_camera.t = (x, y, 0) in the local frame
//
// i.e. their "R(roll, pitch, yaw)" helper composes Rx(roll)·Ry(pitch)·Rz(yaw). The world is
// local east-north-up; theta is the boat's ENU yaw (from east, counter-clockwise). The last
// two factors turn the camera frame (x right, y down, z forward) into the boat frame
// (x forward, y port, z up): with pan = tilt = 0 the camera looks along the bow. pan = +pi/2
// then turns it to starboard (the boat's right, the main shore); positive tilt lowers a
// starboard view towards the water (and, as in the data, raises a port view).
Eigen::Matrix3d BoatFromCameraRotation(double pan, double tilt);
Rigid3d SymphonyWorldFromCamera(double x, double y, double theta, double pan, double tilt);

// The optical axis in the world for these angles (unit vector, ENU).
Eigen::Vector3d SymphonyViewDirection(double theta, double pan, double tilt);

// The local frame's origin in UTM zone 32N used by the dataset's tools (a lake-centre point).
inline constexpr double kSymphonyOriginEasting = 296866.7554855264;
inline constexpr double kSymphonyOriginNorthing = 5442698.88922645;
inline constexpr int kSymphonyUtmZone = 32;
// pan of a camera set on a side; other pans mean the camera is moving.
inline constexpr double kSymphonyPanStarboard = 1.569978;
inline constexpr double kSymphonyTilt = 0.199948;

}  // namespace rivage
