#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "core/geometry/camera_model.h"
#include "core/geometry/rigid3.h"
#include "core/sim/season.h"
#include "core/sim/world.h"

namespace rivage::sim {

struct RenderOptions {
  // Worker threads (image rows are interleaved; the output does not depend on the count).
  int threads = 2;
  // Cast shadow rays towards the sun (trees shade the bank and each other).
  bool shadows = true;
  // Mirror the scene in the water (else the water shows the sky only).
  bool reflections = true;
  // Shadow rays stop after this many metres (trees are at most ~20 m tall).
  double shadow_distance = 45.0;
  void Check() const;
};

// The undistorted viewing ray (x, y, 1) of every pixel of a camera, computed once.
class CameraRays {
 public:
  explicit CameraRays(const CameraModel& camera);
  const Eigen::Vector3d& At(int x, int y) const {
    return rays_[static_cast<size_t>(y) * width_ + x];
  }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  int width_, height_;
  std::vector<Eigen::Vector3d> rays_;
};

struct RenderedFrame {
  cv::Mat image;  // CV_8UC3, BGR
  cv::Mat depth;  // CV_32F: camera z of the surface seen at each pixel; 0 for sky and water
};

// Renders the view of a camera at world_from_camera. `time_s` moves the ripples.
void RenderFrame(const World& world, const Appearance& appearance, const CameraRays& rays,
                 const Rigid3d& world_from_camera, double time_s, const RenderOptions& options,
                 RenderedFrame* out);

// Depth only (no shading), as RenderFrame's depth: for ground truth.
cv::Mat RenderDepth(const World& world, const Appearance& appearance, const CameraRays& rays,
                    const Rigid3d& world_from_camera, int threads);

}  // namespace rivage::sim
