#pragma once

#include <opencv2/core/mat.hpp>

#include "core/flow/dense_sift.h"
#include "core/flow/sift_flow.h"

namespace rivage::flow {

struct BpWorkspace;

// The paper's scene-matching score (§5.3): the energy of a SIFT Flow alignment of two images
// shrunk to 44 × 30 px; low = same scene. Used to fill coarse-alignment
// cost matrices, so descriptors are computed once per frame.
struct SceneMatchOptions {
  int width = 44;
  int height = 30;
  // Lowe's descriptor and the decimating pyramid, not SIFT Flow's default model: the coarse
  // alignment's scores and its benchmarks were calibrated on them (docs/benchmarks.md).
  DenseSiftOptions sift = {/*descriptor=*/SiftDescriptor::kLowe};
  SiftPyramidModel pyramid = SiftPyramidModel::kDecimate;
  // Two levels: 22×15 with a radius-5 window, then 44×30 with radius 2; the coarse window
  // reaches ±10 px at 44×30, as the demo's radius-10 window would, at a quarter of the cost.
  int pyramid_levels = 2;
  int radius = 5;        // top-level window radius
  int lower_radius = 2;  // finer levels: lower_radius + level
  int iterations = 60;   // top-level iterations (the demo's), with the early stop below
  int lower_iterations = 30;
  double tolerance = 1e-4;
  int patience = 5;
  float alpha = 2.0f * 255.0f;
  float truncation = 40.0f * 255.0f;
  float eta = 0.005f * 255.0f;
  // SIFT Flow's multigrid start (SiftFlowOptions::multigrid). Off: the score the coarse
  // alignment was calibrated on.
  bool multigrid = false;
  void Check() const;
};

struct SceneDescriptor {
  SiftPyramid pyramid;  // 44×30 first
  SiftImage sift;       // = pyramid.levels[0]
};

SceneDescriptor ComputeSceneDescriptor(const cv::Mat& image, const SceneMatchOptions& options);
// Energy of aligning b onto a (single thread: cost matrices parallelise over pairs; give
// each thread a workspace to reuse its memory across pairs).
double SceneMatchingEnergy(const SceneDescriptor& a, const SceneDescriptor& b,
                           const SceneMatchOptions& options, BpWorkspace* workspace = nullptr);
double SceneMatchingEnergy(const cv::Mat& a, const cv::Mat& b, const SceneMatchOptions& options);

}  // namespace rivage::flow
