#include "core/align/align_options.h"

#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::align {
namespace {

struct MethodName {
  AlignMethod method;
  const char* name;
};
constexpr MethodName kMethodNames[] = {
    {AlignMethod::kGps, "gps"},         {AlignMethod::kSlam, "slam"},
    {AlignMethod::kOrb, "orb"},         {AlignMethod::kSiftFlow, "siftflow"},
    {AlignMethod::kSeqSlam, "seqslam"}, {AlignMethod::kCnn, "cnn"},
};

}  // namespace

const char* AlignMethodName(AlignMethod method) {
  for (const MethodName& m : kMethodNames)
    if (m.method == method) return m.name;
  return "?";
}

std::optional<AlignMethod> ParseAlignMethod(std::string_view name) {
  for (const MethodName& m : kMethodNames)
    if (name == m.name) return m.method;
  return std::nullopt;
}

bool IsAppearanceMethod(AlignMethod method) {
  return method != AlignMethod::kGps && method != AlignMethod::kSlam;
}

void PathOptions::Check() const {
  RIVAGE_CHECK(max_step >= 1 && max_step <= 8, "PathOptions.max_step must be in [1, 8]");
  RIVAGE_CHECK(min_length >= 1 && min_length <= 1000,
               "PathOptions.min_length must be in [1, 1000]");
  RIVAGE_CHECK(gap_quantile >= 0 && gap_quantile <= 1,
               "PathOptions.gap_quantile must be in [0, 1]");
  RIVAGE_CHECK(max_iterations >= 1, "PathOptions.max_iterations must be >= 1");
}

void AlignOptions::Check() const {
  RIVAGE_CHECK(step_s > 0 && step_s <= 3600, "--step-s must be in (0, 3600] seconds");
  RIVAGE_CHECK(window_m > 0, "--window-m must be > 0");
  RIVAGE_CHECK(window_deg > 0 && window_deg <= 180, "--window-deg must be in (0, 180]");
  RIVAGE_CHECK(pose_max_distance_m > 0, "AlignOptions.pose_max_distance_m must be > 0");
  RIVAGE_CHECK(pose_b_step_s >= 0, "AlignOptions.pose_b_step_s must be >= 0");
  RIVAGE_CHECK(slam_shore_weight >= 0, "AlignOptions.slam_shore_weight must be >= 0");
  RIVAGE_CHECK(orb_features >= 10, "AlignOptions.orb_features must be >= 10");
  RIVAGE_CHECK(orb_max_distance >= 0 && orb_max_distance <= 256,
               "AlignOptions.orb_max_distance must be in [0, 256]");
  RIVAGE_CHECK(seqslam_width >= 4 && seqslam_height >= 4 && seqslam_patch >= 2,
               "AlignOptions.seqslam_width/height must be >= 4 and seqslam_patch >= 2");
  RIVAGE_CHECK(cnn_width >= 1 && cnn_height >= 1, "AlignOptions.cnn_width/height must be >= 1");
  RIVAGE_CHECK(method != AlignMethod::kCnn || !cnn_model.empty(),
               "--method cnn needs --model FILE (an ONNX or Caffe network)");
  RIVAGE_CHECK(threads >= 0, "AlignOptions.threads must be >= 0");
  path.Check();
}

std::string AlignOptions::FeatureKey() const {
  switch (method) {
    case AlignMethod::kOrb:
      return StringPrintf("orb-n%d", orb_features);
    case AlignMethod::kSiftFlow:
      return "siftflow-44x30";
    case AlignMethod::kSeqSlam:
      return StringPrintf("seqslam-%dx%d-p%d", seqslam_width, seqslam_height, seqslam_patch);
    case AlignMethod::kCnn:
      return StringPrintf("cnn-%s-%s-%s-%dx%d", cnn_model.c_str(), cnn_weights.c_str(),
                          cnn_layer.c_str(), cnn_width, cnn_height);
    default:
      return AlignMethodName(method);
  }
}

}  // namespace rivage::align
