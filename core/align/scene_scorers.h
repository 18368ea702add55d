#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/align/align_options.h"

namespace rivage::align {

// One appearance score of the VideoSnapping framework: a feature per image, computed once
// (and cached), then a cost per pair of features (lower = same place).
class SceneScorer {
 public:
  virtual ~SceneScorer() = default;
  // The feature of the image file (thread in [0, threads) for per-thread state). Throws
  // rivage::Error naming the file when it cannot be decoded.
  virtual cv::Mat Extract(const std::string& image_path, int thread) = 0;
  // The features of the matrix's rows (A) and columns (B), before any Cost().
  virtual void Prepare(std::vector<cv::Mat> a, std::vector<cv::Mat> b) {
    a_ = std::move(a);
    b_ = std::move(b);
  }
  // The cost of row i against column j; thread-safe across distinct threads.
  virtual double Cost(size_t i, size_t j, int thread) = 0;

 protected:
  std::vector<cv::Mat> a_, b_;
};

// The scorer of an appearance method (orb, siftflow, seqslam, cnn). Throws rivage::Error on
// bad options, e.g. a cnn model that is missing or not a network OpenCV DNN can read.
std::unique_ptr<SceneScorer> MakeSceneScorer(const AlignOptions& options, int threads);

// The number of cross-checked matches between two sets of 32-byte binary descriptors (rows)
// whose Hamming distance is at most max_distance (exposed for tests).
int CountCrossCheckedMatches(const cv::Mat& a, const cv::Mat& b, int max_distance);

// OpenSeqSLAM's patch normalisation: each patch x patch block of a float image to zero mean
// and unit deviation (flat blocks to 0).
cv::Mat PatchNormalise(const cv::Mat& gray_float, int patch);

}  // namespace rivage::align
