#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include "core/project/records.h"

namespace rivage::compare {

// The paper's three labels for a registered pair (§6.4), the project's vocabulary (names:
// project::QualityName): precise (almost the whole image aligned), coarse (same scene, some
// objects aligned), misaligned (different scenes).
using PairQuality = project::Quality;

// The automatic guess from what the registration itself measures: a pair is precise when its
// forward-backward consistency is high and its energy low, misaligned when its consistency is
// low, coarse otherwise. The defaults were fitted on 202 simulated half-size (352 x 240) pairs
// against the truth classes below (docs/compare.md, "Quality guess": bench/compare_calibration
// and bench/compare_quality_fit.py), refitted 2026-12-23 for SIFT Flow's combined model (the
// release's descriptor, whose energies are larger than Lowe's, and pyramid, five levels); the
// energy scale changes with the image size and the descriptor.
struct QualityGuessOptions {
  double precise_min_consistency = 0.27;
  double precise_max_energy = 2200.0;  // SIFT Flow energy per pixel (normalized_energy)
  double misaligned_max_consistency = 0.10;
  void Check() const;
};

// normalized_energy: SiftFlowResult::normalized_energy; consistency: the consistent fraction
// in [0, 1] (a negative value, i.e. no check run, counts as 0).
PairQuality GuessQuality(double normalized_energy, double consistency,
                         const QualityGuessOptions& options = {});

// The truth class of a registered pair of simulated frames: the share of A's pixels with a
// known true match (core/sim/truth_flow.h) whose flow lands within `within_px` of it.
struct TruthQualityOptions {
  double within_px = 3.0;
  double precise_min_share = 0.5;
  double misaligned_max_share = 0.1;
  // Fewer pixels with a true match than this share of the image: the frames do not see the
  // same place (misaligned) whatever the flow.
  double min_known_share = 0.05;
  void Check() const;
};

struct TruthQuality {
  PairQuality quality = PairQuality::kMisaligned;
  double share_within = 0.0;  // of the pixels with a known true match
  double known_share = 0.0;   // pixels with a known true match / all pixels
};

// flow and truth: CV_32FC2 of the same size; truth is NaN where unknown.
TruthQuality TruthQualityOf(const cv::Mat& flow, const cv::Mat& truth,
                            const TruthQualityOptions& options = {});

}  // namespace rivage::compare
