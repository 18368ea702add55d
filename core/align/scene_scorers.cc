#include "core/align/scene_scorers.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/align/cnn_network.h"
#include "core/flow/dual_layer_bp.h"
#include "core/flow/scene_match.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/image_io.h"
#include "core/util/simd.h"

namespace rivage::align {
namespace {

// Through rivage_image_io, not imgcodecs (whose dependencies slow every start of rivage-cli).
cv::Mat Read(const std::string& path, ImageMode mode) {
  const cv::Mat image = ReadImage(path, mode);
  if (image.empty()) throw Error(path + ": empty image");
  return image;
}

cv::Mat Shrink(const cv::Mat& image, int width, int height) {
  cv::Mat out;
  cv::resize(image, out, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  return out;
}

// orb: negated count of cross-checked ORB matches (a similarity, Fig. 8).
class OrbScorer : public SceneScorer {
 public:
  explicit OrbScorer(const AlignOptions& o) : options_(o) {}
  cv::Mat Extract(const std::string& path, int) override {
    const cv::Mat gray = Read(path, ImageMode::kGray);
    cv::Ptr<cv::ORB> orb = cv::ORB::create(options_.orb_features);
    std::vector<cv::KeyPoint> points;
    cv::Mat descriptors;
    orb->detectAndCompute(gray, cv::noArray(), points, descriptors);
    if (descriptors.empty()) return cv::Mat(0, 32, CV_8U);
    return descriptors;
  }
  double Cost(size_t i, size_t j, int) override {
    return -CountCrossCheckedMatches(a_[i], b_[j], options_.orb_max_distance);
  }

 private:
  AlignOptions options_;
};

// siftflow: the SIFT Flow energy at 44 x 30 (core/flow's scene score); the cached feature is
// the 44 x 30 thumbnail, its SIFT pyramid rebuilt in Prepare (cheap at that size).
class SiftFlowScorer : public SceneScorer {
 public:
  explicit SiftFlowScorer(int threads) : workspaces_(threads) {}
  cv::Mat Extract(const std::string& path, int) override {
    return Shrink(Read(path, ImageMode::kColor), options_.width, options_.height);
  }
  void Prepare(std::vector<cv::Mat> a, std::vector<cv::Mat> b) override {
    da_.clear();
    db_.clear();
    // Frames without a partner in the window have no feature (and are never scored).
    for (const cv::Mat& m : a)
      da_.push_back(m.empty() ? flow::SceneDescriptor()
                              : flow::ComputeSceneDescriptor(m, options_));
    for (const cv::Mat& m : b)
      db_.push_back(m.empty() ? flow::SceneDescriptor()
                              : flow::ComputeSceneDescriptor(m, options_));
  }
  double Cost(size_t i, size_t j, int thread) override {
    return flow::SceneMatchingEnergy(da_[i], db_[j], options_, &workspaces_[thread]);
  }

 private:
  flow::SceneMatchOptions options_;
  std::vector<flow::BpWorkspace> workspaces_;
  std::vector<flow::SceneDescriptor> da_, db_;
};

// seqslam: mean absolute difference of patch-normalised grey thumbnails (OpenSeqSLAM).
class SeqSlamScorer : public SceneScorer {
 public:
  explicit SeqSlamScorer(const AlignOptions& o) : options_(o) {}
  cv::Mat Extract(const std::string& path, int) override {
    cv::Mat small;
    Shrink(Read(path, ImageMode::kGray), options_.seqslam_width, options_.seqslam_height)
        .convertTo(small, CV_32F);
    return PatchNormalise(small, options_.seqslam_patch);
  }
  double Cost(size_t i, size_t j, int) override {
    return cv::norm(a_[i], b_[j], cv::NORM_L1) / static_cast<double>(a_[i].total());
  }

 private:
  AlignOptions options_;
};

// cnn: one layer of a user-supplied network as a whole-image descriptor (cnn_network.h, a
// plugin: OpenCV DNN loads only for this method); cost = -(normalised dot product), the
// paper's Conv3. One network per thread: a cv::dnn::Net is not safe to run from two threads.
class CnnScorer : public SceneScorer {
 public:
  CnnScorer(const AlignOptions& o, int threads) : model_(o.cnn_model) {
    const CnnNetworkSpec spec{o.cnn_model, o.cnn_weights, o.cnn_layer, o.cnn_width, o.cnn_height};
    for (int t = 0; t < threads; ++t) nets_.push_back(OpenCnnNetwork(spec));
  }
  cv::Mat Extract(const std::string& path, int thread) override {
    try {
      return nets_[thread]->Describe(Read(path, ImageMode::kColor));
    } catch (const std::runtime_error& e) {
      if (dynamic_cast<const Error*>(&e)) throw;
      throw Error(std::string(e.what()) + " (" + path + ")");
    }
  }
  double Cost(size_t i, size_t j, int) override {
    if (a_[i].cols != b_[j].cols) throw Error(model_ + ": descriptors differ in size");
    return -a_[i].dot(b_[j]);
  }

 private:
  std::string model_;
  std::vector<std::unique_ptr<CnnNetwork>> nets_;
};

}  // namespace

// Hamming distances of 256-bit descriptors; popcnt where the CPU has it.
RIVAGE_CLONES_POPCNT int CountCrossCheckedMatches(const cv::Mat& a, const cv::Mat& b,
                                                  int max_distance) {
  if (a.empty() || b.empty()) return 0;
  RIVAGE_CHECK(a.cols == 32 && b.cols == 32 && a.type() == CV_8U && b.type() == CV_8U,
               "ORB descriptors must be 32-byte rows");
  thread_local std::vector<int> best_of_a, dist_of_a, best_of_b, dist_of_b;
  best_of_a.assign(a.rows, -1);
  dist_of_a.assign(a.rows, 1 << 20);
  best_of_b.assign(b.rows, -1);
  dist_of_b.assign(b.rows, 1 << 20);
  for (int i = 0; i < a.rows; ++i) {
    uint64_t x[4];
    std::memcpy(x, a.ptr(i), 32);
    for (int j = 0; j < b.rows; ++j) {
      uint64_t y[4];
      std::memcpy(y, b.ptr(j), 32);
      const int d = __builtin_popcountll(x[0] ^ y[0]) + __builtin_popcountll(x[1] ^ y[1]) +
                    __builtin_popcountll(x[2] ^ y[2]) + __builtin_popcountll(x[3] ^ y[3]);
      if (d < dist_of_a[i]) dist_of_a[i] = d, best_of_a[i] = j;
      if (d < dist_of_b[j]) dist_of_b[j] = d, best_of_b[j] = i;
    }
  }
  int count = 0;
  for (int i = 0; i < a.rows; ++i) {
    const int j = best_of_a[i];
    count += j >= 0 && best_of_b[j] == i && dist_of_a[i] <= max_distance;
  }
  return count;
}

cv::Mat PatchNormalise(const cv::Mat& gray_float, int patch) {
  cv::Mat out = gray_float.clone();
  for (int y = 0; y < out.rows; y += patch) {
    for (int x = 0; x < out.cols; x += patch) {
      cv::Mat block =
          out(cv::Rect(x, y, std::min(patch, out.cols - x), std::min(patch, out.rows - y)));
      cv::Scalar mean, dev;
      cv::meanStdDev(block, mean, dev);
      if (dev[0] < 1e-6) {
        block.setTo(0);
      } else {
        block.convertTo(block, CV_32F, 1.0 / dev[0], -mean[0] / dev[0]);
      }
    }
  }
  return out;
}

std::unique_ptr<SceneScorer> MakeSceneScorer(const AlignOptions& options, int threads) {
  switch (options.method) {
    case AlignMethod::kOrb:
      return std::make_unique<OrbScorer>(options);
    case AlignMethod::kSiftFlow:
      return std::make_unique<SiftFlowScorer>(threads);
    case AlignMethod::kSeqSlam:
      return std::make_unique<SeqSlamScorer>(options);
    case AlignMethod::kCnn:
      return std::make_unique<CnnScorer>(options, threads);
    default:
      throw Error(std::string("not an appearance method: ") + AlignMethodName(options.method));
  }
}

}  // namespace rivage::align
