#include "core/flow/scene_match.h"

#include "core/flow/flow_tools.h"
#include "core/flow/sift_flow.h"
#include "core/util/error.h"

namespace rivage {
namespace {

SiftFlowOptions FlowOptions(const SceneMatchOptions& o) {
  SiftFlowOptions f;
  f.sift = o.sift;
  f.pyramid_levels = 1;
  f.top_radius = o.radius;
  f.top_iterations = o.iterations;
  f.tolerance = o.tolerance;
  f.patience = o.patience;
  f.alpha = o.alpha;
  f.truncation = o.truncation;
  f.eta = o.eta;
  f.consistency_threshold = 0;
  f.num_threads = 1;
  return f;
}

}  // namespace

void SceneMatchOptions::Check() const {
  RIVAGE_CHECK(width >= 8 && height >= 8, "scene matching: size must be at least 8x8");
  RIVAGE_CHECK(radius >= 0 && radius <= 40, "scene matching: radius must be in [0, 40]");
  FlowOptions(*this).Check();
}

SceneDescriptor ComputeSceneDescriptor(const cv::Mat& image, const SceneMatchOptions& options) {
  options.Check();
  RIVAGE_CHECK(!image.empty(), "scene matching: empty image");
  SceneDescriptor d;
  d.sift = ComputeDenseSift(ResizeArea(image, options.width, options.height), options.sift, 1);
  return d;
}

double SceneMatchingEnergy(const SceneDescriptor& a, const SceneDescriptor& b, const SceneMatchOptions& options) {
  RIVAGE_CHECK(a.sift.width == b.sift.width && a.sift.height == b.sift.height && !a.sift.empty(),
               "scene matching: descriptors differ in size");
  SiftPyramid pa, pb;
  pa.levels.push_back(a.sift);
  pb.levels.push_back(b.sift);
  return SiftFlowOnPyramids(pa, pb, cv::Mat(), FlowOptions(options), 0, nullptr).energy;
}

double SceneMatchingEnergy(const cv::Mat& a, const cv::Mat& b, const SceneMatchOptions& options) {
  return SceneMatchingEnergy(ComputeSceneDescriptor(a, options), ComputeSceneDescriptor(b, options), options);
}

}  // namespace rivage
