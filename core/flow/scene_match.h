#pragma once

#include <opencv2/core/mat.hpp>

#include "core/flow/dense_sift.h"

namespace rivage {

// The paper's scene-matching score (§5.3): the energy of a SIFT Flow alignment of two images
// shrunk to 44 × 30 px, one pyramid level; low = same scene. Used to fill coarse-alignment
// cost matrices, so descriptors are computed once per frame.
struct SceneMatchOptions {
  int width = 44;
  int height = 30;
  DenseSiftOptions sift;
  int radius = 10;      // the SIFT Flow demo's top-level window
  int iterations = 60;  // the demo's top-level iteration count; early stop below
  double tolerance = 1e-4;
  int patience = 5;
  float alpha = 2.0f * 255.0f;
  float truncation = 40.0f * 255.0f;
  float eta = 0.005f * 255.0f;
  void Check() const;
};

struct SceneDescriptor {
  SiftImage sift;
};

SceneDescriptor ComputeSceneDescriptor(const cv::Mat& image, const SceneMatchOptions& options);
// Energy of aligning b onto a (single thread: cost matrices parallelise over pairs).
double SceneMatchingEnergy(const SceneDescriptor& a, const SceneDescriptor& b, const SceneMatchOptions& options);
double SceneMatchingEnergy(const cv::Mat& a, const cv::Mat& b, const SceneMatchOptions& options);

}  // namespace rivage
