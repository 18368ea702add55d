#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/flow/dense_sift.h"

namespace rivage {
class Feedback;
}  // namespace rivage

namespace rivage::flow {

struct BpWorkspace;

// SIFT Flow (Liu, Yuen & Torralba, TPAMI 2011) as tailored in the paper (§6.2, §6.3).
// The default model (since 2026-12-23) is the "combined" one: the release's descriptor and
// pyramid on five levels, the multigrid start and a sampled-median outside cost, the only
// model at or above the original release on every hard and cross-season pair of
// docs/benchmarks.md. Rivage's earlier default (Lowe's descriptor, decimating pyramid, four
// levels) stays reachable: `register --descriptor lowe --pyramid decimate --levels 4`.
// How the coarse-to-fine pyramid is made and how a level seeds the next one's windows.
enum class SiftPyramidModel {
  // The release's (the default since 2026-12-23): DownsampleSiftRelease, and windows centred on
  // round(2 · bicubic-resized coarser flow) (imresize, pixel centres aligned).
  kRelease,
  // Rivage's first (the default until 2026-12-23): DownsampleSift (Gaussian, decimation),
  // windows centred on round(2 · bilinear flow at x / 2).
  kDecimate,
};

struct SiftFlowOptions {
  DenseSiftOptions sift;  // the release's descriptor by default (DenseSiftOptions)
  SiftPyramidModel pyramid = SiftPyramidModel::kRelease;
  // The cost of a match outside image 2: the release's exact rule (its data-term histogram,
  // about the median plus the minimum in-image cost) instead of a sampled median.
  bool release_outside_cost = false;
  // Coarse-to-fine levels, built on the descriptor images. Five (the release has four): the
  // top level's window then reaches twice as far (e.g. 20×15 at 320×240), which large
  // rotations need (fruits in docs/benchmarks.md); images need ≥ 25 px on each side.
  int pyramid_levels = 5;
  float alpha = 2.0f * 255.0f;        // smoothness slope α, per pixel of flow difference
  float truncation = 40.0f * 255.0f;  // smoothness cap d
  float eta = 0.005f * 255.0f;        // small-displacement weight η (doubled per coarser level)
  // Data-term cap: min(‖s1 − s2‖₁, data_truncation); 0 = none (the release's default).
  float data_truncation = 0.0f;
  int top_radius = 10;  // search window radius at the coarsest level (centred on 0)
  // At finer level k (0 = finest) the radius is lower_radius + k: 5, 4, 3, 2 for 5 levels.
  int lower_radius = 2;
  int top_iterations = 60;
  int lower_iterations = 30;
  // Early stop of a level's BP after `patience` iterations without lowering the best energy by
  // more than `tolerance` (relative). The release always runs every iteration (patience 0);
  // on the aloe pair these defaults cost +0.2 % energy, the same EPE, 40 % less time (measured
  // with Lowe's descriptor on four levels).
  double tolerance = 1e-3;
  int patience = 3;
  // Multigrid start of each level's BP (the release's "hierarchy", BpProblem::grids): the
  // level's problem on 2×2-grouped pixels is solved first and starts it, from top_grids
  // nested groupings at the top level and levels − 1 − k at finer level k (1, 2, 3, 4 for 5
  // levels), each for grid_iterations. Without it BP misses large displacements (graffiti
  // graf1 -> graf3, Lowe's descriptor on four levels: 38.5 % of the pixels within 3 px, with it
  // 72.8 %, the release 62.2 %; docs/benchmarks.md). The default since 2026-12-15 (compare's
  // quality guess was refitted with it); false gives the earlier zero start (`register
  // --no-multigrid`).
  bool multigrid = true;
  int top_grids = 2;
  int grid_iterations = 2;
  // §6.2 shore bias: the data term at mask pixels is multiplied by this.
  float mask_weight = 1.5f;
  // Forward–backward check: a second flow from image 2 to image 1; a pixel is consistent when
  // the two flows cancel within this many pixels. 0 skips the backward flow.
  float consistency_threshold = 1.0f;
  // The backward flow stops at this pyramid level k (0 = full resolution; at most the top level)
  // and is upsampled to full resolution (nearest, times 2^k) for the check, whose threshold then
  // grows by (2^k − 1) / 2 px for the coarse flow's rounding. At 1 (half resolution) the backward
  // flow costs about a third of the forward one and the check passes nearly the same pixels
  // (docs/benchmarks.md).
  int consistency_level = 1;
  int num_threads = 0;  // 0 = all cores

  // Everything above as the original release defines it: its descriptor, pyramid, window
  // seeding, outside cost, multigrid start and four levels (docs/benchmarks.md measures each).
  void UseReleaseModel() {
    sift.descriptor = SiftDescriptor::kRelease;
    pyramid = SiftPyramidModel::kRelease;
    release_outside_cost = true;
    multigrid = true;
    pyramid_levels = 4;
  }
  // Rivage's default until 2026-12-23: Lowe's descriptor, the decimating pyramid, four levels
  // (the rest as now). Cheaper, but below the original release on pairs with large changes of
  // light (docs/benchmarks.md).
  void UsePreviousDefaultModel() {
    sift.descriptor = SiftDescriptor::kLowe;
    pyramid = SiftPyramidModel::kDecimate;
    pyramid_levels = 4;
  }
  void Check() const;
  // Every option that changes the flow, as text (num_threads does not): a result stored under
  // another key was made by another model and must be redone. A new option goes in here too.
  std::string ModelKey() const;
  // Window radius at level k (0 = finest) of a `levels`-level pyramid.
  int RadiusAt(int level, int levels) const {
    return level == levels - 1 ? top_radius : lower_radius + level;
  }
  // Number of nested 2×2 groupings that start level k's BP (0 without multigrid).
  int GridsAt(int level, int levels) const {
    if (!multigrid) return 0;
    return level == levels - 1 ? top_grids : levels - 1 - level;
  }
};

// Per-level statistics (coarsest first).
struct SiftFlowLevel {
  int width = 0;
  int height = 0;
  int radius = 0;
  int iterations = 0;
  double energy = 0.0;
  double seconds = 0.0;
};

struct SiftFlowResult {
  cv::Mat flow;  // CV_32FC2, integer-valued: image 1 pixel p matches image 2 at p + flow
  cv::Mat cost;  // CV_32F, ‖s1(p) − s2(p + w)‖₁ (unweighted), -1 where p + w is outside
  double energy = 0.0;             // the full energy at the finest level (mask weights included)
  double normalized_energy = 0.0;  // energy / pixels
  double data_energy = 0.0;        // Σ weighted data term alone
  cv::Mat consistency;  // CV_8U, 255 = forward–backward consistent, empty without the check
  double consistent_fraction = -1.0;  // over pixels whose match is inside image 2; -1 = not run
  std::vector<SiftFlowLevel> levels;
  double sift_seconds = 0.0;
  double total_seconds = 0.0;
};

// The descriptor pyramid of one image: levels[0] is full resolution.
struct SiftPyramid {
  std::vector<SiftImage> levels;
  // Set when levels[0] is made row by row where it is read instead of kept (its data empty,
  // its size set): 128 bytes a pixel that are never whole in memory.
  std::shared_ptr<const ReleaseSiftRows> finest_rows;
};
// keep_finest false: levels[0] is streamed (finest_rows) where the options allow it (the
// release's descriptor and pyramid, the defaults), else kept.
SiftPyramid BuildSiftPyramid(const cv::Mat& image, const SiftFlowOptions& options,
                             bool keep_finest = true);

// Registers image2 onto image1 (both 8-bit gray or BGR, same size). mask: empty or an 8-bit
// image of image1's size, nonzero = shore (weighted by mask_weight). feedback may be null.
// beside_pyramids (optional): the caller's work to run on a core of its own while the
// descriptor pyramids are made on the others, the second by whichever core is free first
// (rivage-cli register faults its memory in there).
SiftFlowResult ComputeSiftFlow(const cv::Mat& image1, const cv::Mat& image2, const cv::Mat& mask,
                               const SiftFlowOptions& options, Feedback* feedback = nullptr,
                               const std::function<void()>& beside_pyramids = {});

// What ComputeSiftFlow's big buffers (BigBlockArena's blocks) come to at their peak, for images
// of width × height: a little above what they reach (sift_flow_test.cc measures it), so that a
// caller can have the memory faulted in ahead (rivage-cli register).
size_t SiftFlowArenaPeak(int width, int height, const SiftFlowOptions& options);

// The same on prebuilt pyramids (local search reuses them). first_level > 0 stops early at
// that level (e.g. first_level = levels − 1: top level only); the flow is then at that
// level's size. No consistency check here. workspace (optional): solver memory kept by the
// caller across calls (loops over many pairs), one per thread.
// coarser (optional): the result of an earlier call on the same pyramids that stopped at a
// coarser level; this call goes on from it (its levels come first in the result's), exactly as
// one call down to first_level would.
// costed (optional): called with k once level k's data cost is built; from then on this call
// reads neither a.levels[k] nor b.levels[k] (the caller may free them: ComputeSiftFlow does, so
// that the finest level's messages take the descriptors' memory instead of fresh pages).
SiftFlowResult SiftFlowOnPyramids(const SiftPyramid& a, const SiftPyramid& b, const cv::Mat& mask,
                                  const SiftFlowOptions& options, int first_level, Feedback* stage,
                                  BpWorkspace* workspace = nullptr,
                                  const SiftFlowResult* coarser = nullptr,
                                  const std::function<void(int)>& costed = {});

// The SIFT Flow energy of any integer flow (e.g. another method's, rounded) between two
// descriptor images, with the options' parameters at level 0: lets baselines be compared on
// the objective Rivage minimises.
double SiftFlowEnergyOf(const SiftImage& a, const SiftImage& b, const cv::Mat& flow,
                        const cv::Mat& mask, const SiftFlowOptions& options);

}  // namespace rivage::flow
