#include "core/flow/scene_match.h"

#include "core/flow/flow_tools.h"
#include "core/flow/sift_flow.h"
#include "core/util/error.h"

namespace rivage::flow {
namespace {

SiftFlowOptions FlowOptions(const SceneMatchOptions& o) {
  SiftFlowOptions f;
  f.sift = o.sift;
  f.pyramid = o.pyramid;
  f.pyramid_levels = o.pyramid_levels;
  f.top_radius = o.radius;
  f.lower_radius = o.lower_radius;
  f.top_iterations = o.iterations;
  f.lower_iterations = o.lower_iterations;
  f.tolerance = o.tolerance;
  f.patience = o.patience;
  f.alpha = o.alpha;
  f.truncation = o.truncation;
  f.eta = o.eta;
  f.multigrid = o.multigrid;
  f.consistency_threshold = 0;
  f.num_threads = 1;
  return f;
}

}  // namespace

void SceneMatchOptions::Check() const {
  RIVAGE_CHECK(width >= 8 && height >= 8, "scene matching: size must be at least 8x8");
  RIVAGE_CHECK(pyramid_levels >= 1 && pyramid_levels <= 3,
               "scene matching: pyramid_levels must be in [1, 3]");
  FlowOptions(*this).Check();
}

SceneDescriptor ComputeSceneDescriptor(const cv::Mat& image, const SceneMatchOptions& options) {
  options.Check();
  RIVAGE_CHECK(!image.empty(), "scene matching: empty image");
  SceneDescriptor d;
  SiftFlowOptions f = FlowOptions(options);
  d.pyramid = BuildSiftPyramid(ResizeArea(image, options.width, options.height), f);
  d.sift = d.pyramid.levels[0];
  return d;
}

double SceneMatchingEnergy(const SceneDescriptor& a, const SceneDescriptor& b,
                           const SceneMatchOptions& options, BpWorkspace* workspace) {
  RIVAGE_CHECK(a.sift.width == b.sift.width && a.sift.height == b.sift.height && !a.sift.empty(),
               "scene matching: descriptors differ in size");
  RIVAGE_CHECK(static_cast<int>(a.pyramid.levels.size()) == options.pyramid_levels &&
                   b.pyramid.levels.size() == a.pyramid.levels.size(),
               "scene matching: descriptors were computed with other options");
  return SiftFlowOnPyramids(a.pyramid, b.pyramid, cv::Mat(), FlowOptions(options), 0, nullptr,
                            workspace)
      .energy;
}

double SceneMatchingEnergy(const cv::Mat& a, const cv::Mat& b, const SceneMatchOptions& options) {
  return SceneMatchingEnergy(ComputeSceneDescriptor(a, options), ComputeSceneDescriptor(b, options),
                             options);
}

}  // namespace rivage::flow
