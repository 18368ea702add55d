#include "core/geometry/camera_model.h"

#include <cmath>

namespace rivage {

Eigen::Vector2d CameraModel::Distort(const Eigen::Vector2d& n) const {
  const double x = n.x(), y = n.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y};
}

Eigen::Vector2d CameraModel::Undistort(const Eigen::Vector2d& d) const {
  Eigen::Vector2d n = d;
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector2d error = Distort(n) - d;
    if (error.squaredNorm() < 1e-24) break;
    n -= error;
  }
  return n;
}

bool CameraModel::Project(const Eigen::Vector3d& p, Eigen::Vector2d* pixel) const {
  if (p.z() <= 1e-9) return false;
  const Eigen::Vector2d n(p.x() / p.z(), p.y() / p.z());
  // Far outside the field of view the polynomial folds back; refuse such points.
  if (n.squaredNorm() > 2.0) return false;
  const Eigen::Vector2d d = Distort(n);
  *pixel = {fx * d.x() + cx, fy * d.y() + cy};
  return true;
}

Eigen::Vector3d CameraModel::Unproject(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d d((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
  const Eigen::Vector2d n = Undistort(d);
  return {n.x(), n.y(), 1.0};
}

CameraModel CameraModel::Scaled(double scale) const {
  CameraModel out = *this;
  out.width = static_cast<int>(std::lround(width * scale));
  out.height = static_cast<int>(std::lround(height * scale));
  out.fx = fx * scale;
  out.fy = fy * scale;
  // Pixel centres at integers: a pixel centre c maps to (c + 0.5) * scale - 0.5.
  out.cx = (cx + 0.5) * scale - 0.5;
  out.cy = (cy + 0.5) * scale - 0.5;
  return out;
}

}  // namespace rivage
