// Change candidates and reprojected annotations on the simulator (the tiny preset's world,
// half size), against its truth.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "core/changes/change_candidates.h"
#include "core/changes/reproject.h"
#include "core/flow/flow_tools.h"
#include "core/flow/sift_flow.h"
#include "core/sim/renderer.h"
#include "core/util/error.h"
#include "tests/core/sim/sim_test_util.h"

namespace rivage {
namespace {

using sim::testing::Day;
using sim::testing::ShorePose;
using sim::testing::TestWorld;

const CameraModel kCamera = CameraModel::SymphonyAxis().Scaled(0.5);

cv::Mat Depth(const Rigid3d& pose, long day) {
  static const sim::CameraRays rays(kCamera);
  return sim::RenderDepth(TestWorld(), sim::MakeAppearance(7, day, 12, 0), rays, pose, 2);
}

// The change's true image region in a frame: where the surface seen before it and after it
// differ.
cv::Mat ChangeRegion(const Rigid3d& pose, const sim::WorldChange& change) {
  const cv::Mat before = Depth(pose, change.day - 5), after = Depth(pose, change.day + 5);
  cv::Mat region = cv::abs(before - after) > 0.5;
  // Only near the change (a leaf gap elsewhere does not count).
  cv::Mat near = cv::Mat::zeros(region.size(), CV_8U);
  Eigen::Vector2d centre;
  const Eigen::Vector3d in_camera = pose.Inverse() * change.position;
  if (kCamera.Project(in_camera, &centre)) {
    cv::circle(near, cv::Point(centre.x(), centre.y()),
               static_cast<int>(2 * kCamera.fx * change.radius / in_camera.z()), 255, cv::FILLED);
  }
  return region & near;
}

// The shore map a frame's SLAM would give: surface points of a pixel grid.
std::vector<Eigen::Vector3d> SurfacePoints(const Rigid3d& pose, long day) {
  const cv::Mat depth = Depth(pose, day);
  std::vector<Eigen::Vector3d> points;
  for (int y = 3; y < depth.rows; y += 6)
    for (int x = 3; x < depth.cols; x += 6)
      if (const float z = depth.at<float>(y, x); z > 0)
        points.push_back(pose * (kCamera.Unproject({x, y}) * static_cast<double>(z)));
  return points;
}

double Iou(const cv::Mat& a, const cv::Mat& b) {
  return cv::countNonZero(a & b) / std::max(1.0, static_cast<double>(cv::countNonZero(a | b)));
}

cv::Mat Fill(const std::vector<Eigen::Vector2d>& polygon) {
  cv::Mat m = cv::Mat::zeros(kCamera.height, kCamera.width, CV_8U);
  std::vector<cv::Point> points;
  for (const Eigen::Vector2d& p : polygon)
    points.emplace_back(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
  if (!points.empty()) cv::fillPoly(m, std::vector<std::vector<cv::Point>>{points}, 255);
  return m;
}

cv::Mat BoxOf(const cv::Mat& region) {
  cv::Mat m = cv::Mat::zeros(region.size(), CV_8U);
  m(cv::boundingRect(region)).setTo(255);
  return m;
}

// The arc length of the main boat path nearest a change.
double ArcNear(const sim::WorldChange& change) {
  const sim::World& world = TestWorld();
  double s0 = 0, best = 1e18;
  for (double s = 0; s < world.main_loop().length; s += 0.5) {
    const double d = (world.main_loop().At(s) - change.position.head<2>()).norm();
    if (d < best) best = d, s0 = s;
  }
  return s0;
}

struct RegisteredPair {
  cv::Mat reference, warped, consistency;
};

// A frame at `pose` on `day` (hour `hour`) and another frame registered onto it by SIFT Flow
// (consistency check on), as a comparison's pair is.
RegisteredPair Register(const Rigid3d& pose, long day, double hour, const Rigid3d& other_pose,
                        long other_day, double other_hour) {
  static const sim::CameraRays rays(kCamera);
  sim::RenderedFrame a, b;
  sim::RenderFrame(TestWorld(), sim::MakeAppearance(7, day, hour, 0), rays, pose, 0, {}, &a);
  sim::RenderFrame(TestWorld(), sim::MakeAppearance(7, other_day, other_hour, 0), rays, other_pose,
                   0, {}, &b);
  flow::SiftFlowOptions options;
  options.num_threads = 2;
  const flow::SiftFlowResult flow = flow::ComputeSiftFlow(a.image, b.image, {}, options);
  return {a.image, flow::WarpByFlow(b.image, flow.flow), flow.consistency};
}

// The boat pulled up on the bank (change 3), seen by a survey ten days after it came, and a
// frame of the same place from a pass 0.5 m along and 1 m further out, `days` later (negative:
// before the boat) at `hour`, registered onto it. `truth`: the boat's box in the first frame.
RegisteredPair BoatPair(int days, double hour, cv::Rect* truth = nullptr) {
  const sim::World& world = TestWorld();
  const sim::WorldChange& change = world.changes()[2];
  const double s0 = ArcNear(change);
  const Rigid3d pose = ShorePose(world, s0 - 1.0), other = ShorePose(world, s0 - 0.5, 1.0);
  if (truth != nullptr) *truth = cv::boundingRect(ChangeRegion(pose, change));
  return Register(pose, change.day + 10, 11.0, other, change.day + 10 + days, hour);
}

// Against a frame from three weeks earlier at another hour (before the boat): one of the
// pair's three strongest candidates covers the boat.
TEST(ChangeCandidatesSim, APlantedChangeInViewIsAmongTheStrongest) {
  cv::Rect truth;
  const RegisteredPair pair = BoatPair(-20, 14.5, &truth);
  ASSERT_GT(truth.area(), 400);
  const auto candidates = changes::SuggestChanges(pair.reference, pair.warped, pair.consistency, {},
                                                  changes::CandidateOptions());
  int rank = -1;
  for (size_t k = 0; k < candidates.size() && rank < 0; ++k)
    if ((candidates[k].bbox & truth).area() > 0) rank = static_cast<int>(k);
  EXPECT_GE(rank, 0) << truth;
  EXPECT_LT(rank, 3) << truth;
}

// Against a frame of the same day (another pass, nothing changed): its candidates are weak
// beside the changed pair's strongest, where the first version (no shift tolerance, the
// consistency gate) ranked the unchanged pair's misfit above the boat.
TEST(ChangeCandidatesSim, AnUnchangedPairGivesWeakCandidates) {
  const RegisteredPair changed = BoatPair(-20, 14.5), same = BoatPair(0, 11.1);
  auto strongest = [](const RegisteredPair& pair, const changes::CandidateOptions& options) {
    const auto candidates =
        changes::SuggestChanges(pair.reference, pair.warped, pair.consistency, {}, options);
    return candidates.empty() ? 0.0 : candidates[0].score;
  };
  const changes::CandidateOptions options;
  EXPECT_LT(strongest(same, options), 0.25 * strongest(changed, options));
  changes::CandidateOptions first;
  first.shift_radius_px = 0;
  first.min_consistent_fraction = 0.3;
  first.area_exponent = 0;
  EXPECT_GT(strongest(same, first), strongest(changed, first));
}

// An annotation drawn around the planted boat (change 3) in one survey's frame, reprojected
// into another survey's frame of the place (3 m further along, on a pass 1.5 m further out):
// it covers the boat's true image region there.
TEST(Reproject, AnAnnotationAroundAChangeCoversItInAnotherSurveysFrame) {
  const sim::World& world = TestWorld();
  const sim::WorldChange& change = world.changes()[2];
  ASSERT_EQ(change.kind, "new_object");
  const double s0 = ArcNear(change);
  const Rigid3d source = ShorePose(world, s0 - 2.0);
  const Rigid3d target = ShorePose(world, s0 + 3.0, 1.5);
  const cv::Mat source_region = ChangeRegion(source, change);
  const cv::Mat target_region = ChangeRegion(target, change);
  ASSERT_GT(cv::countNonZero(source_region), 300);
  ASSERT_GT(cv::countNonZero(target_region), 300);
  // The annotation: the box around the boat in the source frame, placed as AnnotatePair does
  // (its centre on the shore map).
  const cv::Rect box = cv::boundingRect(source_region);
  const std::vector<Eigen::Vector2d> polygon = {{box.x, box.y},
                                                {box.x + box.width, box.y},
                                                {box.x + box.width, box.y + box.height},
                                                {box.x, box.y + box.height}};
  const Eigen::Vector3d place =
      changes::PlaceOfPixel({box.x + box.width / 2.0, box.y + box.height / 2.0}, source, kCamera,
                            SurfacePoints(source, change.day + 5));
  const auto reprojected =
      changes::ReprojectPolygon(polygon, source, kCamera, place, target, kCamera);
  ASSERT_GE(reprojected.size(), 3u);
  const cv::Mat drawn = Fill(reprojected);
  const double iou = Iou(drawn, BoxOf(target_region));
  EXPECT_GT(iou, 0.5);
  EXPECT_GT(cv::countNonZero(drawn & target_region), 0.8 * cv::countNonZero(target_region));
  // Hidden: from a camera turned away, or with the place beyond the depth limit.
  Rigid3d away = target;
  away.rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ())) * away.rotation;
  EXPECT_TRUE(changes::ReprojectPolygon(polygon, source, kCamera, place, away, kCamera).empty());
  changes::ReprojectOptions near;
  near.max_depth_m = 3.0;
  EXPECT_TRUE(
      changes::ReprojectPolygon(polygon, source, kCamera, place, target, kCamera, near).empty());
}

// A polygon partly out of the other frame is clipped to its image, not dropped.
TEST(Reproject, PolygonsAreClippedToTheImage) {
  CameraModel camera = kCamera;
  camera.k1 = camera.k2 = camera.p1 = camera.p2 = 0;
  const Rigid3d source;  // at the origin looking along +z
  Rigid3d target;
  target.translation = Eigen::Vector3d(1.0, 0, 0);  // 1 m to the right: the box moves left
  const std::vector<Eigen::Vector2d> polygon = {{20, 100}, {120, 100}, {120, 160}, {20, 160}};
  const Eigen::Vector3d place = camera.Unproject({70, 130}) * 10.0;
  const auto out = changes::ReprojectPolygon(polygon, source, camera, place, target, camera);
  ASSERT_GE(out.size(), 4u);
  double min_x = 1e9, max_x = -1e9;
  for (const Eigen::Vector2d& p : out) {
    EXPECT_GE(p.x(), -0.5 - 1e-9);
    EXPECT_LE(p.x(), camera.width - 0.5 + 1e-9);
    min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x());
    EXPECT_GT(p.y(), 99.9);
    EXPECT_LT(p.y(), 160.1);
  }
  EXPECT_NEAR(min_x, -0.5, 1e-9);                   // clipped at the left edge
  EXPECT_NEAR(max_x, 120 - camera.fx * 0.1, 1e-6);  // 1 m at 10 m: fx / 10 px to the left
  EXPECT_THROW(changes::ReprojectOptions{-1.0}.Check(), Error);
}

}  // namespace
}  // namespace rivage
