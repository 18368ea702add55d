#pragma once

#include <Eigen/Core>

namespace rivage {

// Pinhole camera with radial-tangential (Brown/OpenCV "plumb bob") distortion. Camera frame:
// x right, y down, z along the optical axis. Pixel centres at integer coordinates
// (OpenCV's convention), so the principal point is in pixels as calibrated.
struct CameraModel {
  int width = 704;
  int height = 480;
  double fx = 759.308012;
  double fy = 690.43984;
  double cx = 370.91545;
  double cy = 250.909693;
  double k1 = -0.302805;
  double k2 = 0.171088;
  double p1 = 0.001151;
  double p2 = -0.00038;
  double k3 = 0.0;

  // The Symphony Lake boat's Axis P5512-E, as calibrated by the dataset's authors (the
  // member defaults above).
  static CameraModel SymphonyAxis() { return CameraModel(); }

  bool HasDistortion() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0 || k3 != 0; }

  // Applies distortion to normalised image coordinates (x/z, y/z).
  Eigen::Vector2d Distort(const Eigen::Vector2d& normalized) const;
  // Inverse of Distort by fixed-point iteration (converges for this lens over the image).
  Eigen::Vector2d Undistort(const Eigen::Vector2d& distorted) const;

  // Projects a point in the camera frame to pixels. Returns false when behind the camera.
  bool Project(const Eigen::Vector3d& point_in_camera, Eigen::Vector2d* pixel) const;
  // The unit-z ray (x, y, 1) in the camera frame through a pixel.
  Eigen::Vector3d Unproject(const Eigen::Vector2d& pixel) const;

  bool InImage(const Eigen::Vector2d& pixel, double margin = 0.0) const {
    return pixel.x() >= -0.5 + margin && pixel.y() >= -0.5 + margin &&
           pixel.x() < width - 0.5 - margin && pixel.y() < height - 0.5 - margin;
  }

  // The same camera for images resized by `scale` (e.g. 0.5 for the half-size mode).
  CameraModel Scaled(double scale) const;
};

}  // namespace rivage
