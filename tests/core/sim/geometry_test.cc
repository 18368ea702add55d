// The renderer against ground truth: what it draws is where the true pose projects the
// world, and the true correspondence agrees with re-projection both ways.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "core/sim/renderer.h"
#include "core/sim/truth_flow.h"
#include "tests/core/sim/sim_test_util.h"

namespace rivage::sim {
namespace {

using testing::Day;
using testing::ShorePose;
using testing::TestWorld;

const CameraModel kCamera = CameraModel::SymphonyAxis().Scaled(0.25);  // 176 x 120: fast

TEST(SimGeometry, DepthBackProjectsOntoItsPixel) {
  const World& world = TestWorld();
  const Appearance app = MakeAppearance(7, Day(2014, 6, 16), 11.0, 0.1);
  const CameraRays rays(kCamera);
  const Rigid3d pose = ShorePose(world, world.tiny_start() + 30.0);
  RenderedFrame frame;
  RenderFrame(world, app, rays, pose, 0.0, RenderOptions(), &frame);
  const Rigid3d camera_from_world = pose.Inverse();
  int checked = 0;
  for (int y = 0; y < kCamera.height; y += 3)
    for (int x = 0; x < kCamera.width; x += 3) {
      const float z = frame.depth.at<float>(y, x);
      if (z <= 0) continue;
      const Eigen::Vector3d point = pose * (rays.At(x, y) * static_cast<double>(z));
      Eigen::Vector2d pixel;
      ASSERT_TRUE(kCamera.Project(camera_from_world * point, &pixel));
      EXPECT_NEAR(pixel.x(), x, 1e-3);
      EXPECT_NEAR(pixel.y(), y, 1e-3);
      EXPECT_GT(point.z(), app.water_level_z - 1e-6);  // nothing drawn is under water
      ++checked;
    }
  EXPECT_GT(checked, 300);  // the shore fills a good part of the view
}

// Points on known geometry (the trunks of the trees), projected with the true pose, land
// where the renderer drew a surface at that distance, unless something is in front.
TEST(SimGeometry, KnownPointsProjectWhereRendered) {
  const World& world = TestWorld();
  const Appearance app =
      MakeAppearance(7, Day(2014, 1, 10), 11.0, 0.1);  // bare trees: trunks visible
  const CameraRays rays(kCamera);
  int seen = 0, matched = 0;
  for (double along : {10.0, 45.0, 80.0}) {
    const Rigid3d pose = ShorePose(world, world.tiny_start() + along);
    const Rigid3d camera_from_world = pose.Inverse();
    RenderedFrame frame;
    RenderFrame(world, app, rays, pose, 0.0, RenderOptions(), &frame);
    for (const Primitive& p : world.primitives()) {
      if (p.shape != Shape::kCylinder || p.material != Material::kBark || p.radius < 0.15) continue;
      if (!world.Present(p, app)) continue;
      // The point of the trunk facing the camera, 0.6 m above its foot.
      const Eigen::Vector3d axis = (p.b - p.a).normalized();
      const Eigen::Vector3d on_axis = p.a + axis * 1.0;
      Eigen::Vector3d to_camera = pose.translation - on_axis;
      to_camera -= axis * axis.dot(to_camera);
      const Eigen::Vector3d point = on_axis + to_camera.normalized() * p.radius;
      Eigen::Vector2d pixel;
      const Eigen::Vector3d in_camera = camera_from_world * point;
      if (!kCamera.Project(in_camera, &pixel) || !kCamera.InImage(pixel, 1.0) || in_camera.z() > 60)
        continue;
      const Eigen::Vector3d dir = (point - pose.translation).normalized();
      Hit hit;
      const double distance = (point - pose.translation).norm();
      if (world.Intersect(pose.translation, dir, 1e-3, distance - 0.05, app, &hit))
        continue;  // hidden
      if (dir.z() < 0 && (app.water_level_z - pose.translation.z()) / dir.z() < distance) continue;
      ++seen;
      // The nearest pixel centres are within a pixel of the point: one of them sees the trunk
      // at the point's depth (up to the trunk's curvature).
      const int x0 = static_cast<int>(std::floor(pixel.x())),
                y0 = static_cast<int>(std::floor(pixel.y()));
      bool found = false;
      for (int y = y0; y <= y0 + 1; ++y)
        for (int x = x0; x <= x0 + 1; ++x) {
          if (x < 0 || y < 0 || x >= kCamera.width || y >= kCamera.height) continue;
          found |=
              std::abs(frame.depth.at<float>(y, x) - in_camera.z()) < 0.02 * in_camera.z() + 0.05;
        }
      matched += found;
    }
  }
  EXPECT_GE(seen, 5);
  EXPECT_EQ(matched, seen);
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

void ExpectRoundTrip(const Appearance& app_a, const Rigid3d& pose_a, const Appearance& app_b,
                     const Rigid3d& pose_b, double min_known) {
  const World& world = TestWorld();
  const cv::Mat ab = TrueCorrespondence(world, kCamera, app_a, pose_a, app_b, pose_b);
  const cv::Mat ba = TrueCorrespondence(world, kCamera, app_b, pose_b, app_a, pose_a);
  const CameraRays rays(kCamera);
  const cv::Mat depth_a = RenderDepth(world, app_a, rays, pose_a, 2);
  const cv::Mat depth_b = RenderDepth(world, app_b, rays, pose_b, 2);
  const Rigid3d b_from_world = pose_b.Inverse();
  std::vector<double> loop_error, depth_error;
  int known = 0;
  for (int y = 0; y < kCamera.height; ++y)
    for (int x = 0; x < kCamera.width; ++x) {
      const cv::Vec2f f = ab.at<cv::Vec2f>(y, x);
      if (depth_a.at<float>(y, x) <= 0) {
        EXPECT_TRUE(std::isnan(f[0])) << "sky or water must have no match";
        continue;
      }
      if (std::isnan(f[0])) continue;
      ++known;
      const double bx = x + f[0], by = y + f[1];
      // Agrees with re-projection of A's depth through B's true pose.
      const Eigen::Vector3d point =
          pose_a * (rays.At(x, y) * static_cast<double>(depth_a.at<float>(y, x)));
      Eigen::Vector2d pixel;
      ASSERT_TRUE(kCamera.Project(b_from_world * point, &pixel));
      EXPECT_NEAR(pixel.x(), bx, 1e-3);
      EXPECT_NEAR(pixel.y(), by, 1e-3);
      const int qx = static_cast<int>(std::lround(bx)), qy = static_cast<int>(std::lround(by));
      if (qx < 0 || qy < 0 || qx >= kCamera.width || qy >= kCamera.height) continue;
      // B sees that point at that pixel: its depth there is the point's depth in B.
      depth_error.push_back(std::abs(depth_b.at<float>(qy, qx) - (b_from_world * point).z()) /
                            (b_from_world * point).z());
      const cv::Vec2f g = ba.at<cv::Vec2f>(qy, qx);
      if (std::isnan(g[0])) continue;
      loop_error.push_back(std::hypot(qx + g[0] - x, qy + g[1] - y));
    }
  const double fraction = static_cast<double>(known) / (kCamera.width * kCamera.height);
  EXPECT_GT(fraction, min_known);
  ASSERT_GT(loop_error.size(), 100u);
  // Back to where it started, up to the rounding to B's pixel grid.
  EXPECT_LT(Median(loop_error), 0.8);
  EXPECT_LT(Median(depth_error), 0.02);
}

TEST(SimGeometry, TrueCorrespondenceRoundTripsWithinASurvey) {
  const World& world = TestWorld();
  const Appearance app = MakeAppearance(7, Day(2014, 6, 16), 11.0, 0.1);
  const double s = world.tiny_start() + 30.0;
  ExpectRoundTrip(app, ShorePose(world, s), app, ShorePose(world, s + 1.2, 0.3), 0.2);
}

TEST(SimGeometry, TrueCorrespondenceRoundTripsAcrossDates) {
  const World& world = TestWorld();
  const Appearance june = MakeAppearance(7, Day(2014, 6, 16), 11.0, 0.1);
  const Appearance march =
      MakeAppearance(7, Day(2014, 3, 14), 14.0, 0.8);  // bare trees, lower water
  const double s = world.tiny_start() + 60.0;
  ExpectRoundTrip(june, ShorePose(world, s), march, ShorePose(world, s - 0.8, -0.6), 0.05);
}

// An independent truth, not the renderer's depth nor the simulator's projection: turning the
// camera about its centre moves every pixel by the rotation's homography, whatever the depth
// (no parallax, nothing newly hidden). The expected match is computed with OpenCV's own lens
// model: cv::undistortPoints to a ray of A, the rotation, cv::projectPoints into B.
TEST(SimGeometry, PureRotationFlowIsTheHomographyOfOpenCvsLensModel) {
  const World& world = TestWorld();
  const Appearance app = MakeAppearance(7, Day(2014, 6, 16), 11.0, 0.1);
  const Rigid3d pose_a = ShorePose(world, world.tiny_start() + 40.0);
  const Eigen::Matrix3d turn =  // 4° about the camera's y (pan) then 1.5° about its x (tilt)
      (Eigen::AngleAxisd(4.0 * M_PI / 180, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(1.5 * M_PI / 180, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Rigid3d pose_b(pose_a.RotationMatrix() * turn, pose_a.translation);
  const cv::Mat flow = TrueCorrespondence(world, kCamera, app, pose_a, app, pose_b);

  const cv::Matx33d k(kCamera.fx, 0, kCamera.cx, 0, kCamera.fy, kCamera.cy, 0, 0, 1);
  const std::vector<double> dist = {kCamera.k1, kCamera.k2, kCamera.p1, kCamera.p2, kCamera.k3};
  std::vector<cv::Point2d> pixels_a;
  for (int y = 0; y < kCamera.height; y += 2)
    for (int x = 0; x < kCamera.width; x += 2) pixels_a.emplace_back(x, y);
  std::vector<cv::Point2d> rays_a;
  cv::undistortPoints(
      pixels_a, rays_a, k, dist, cv::noArray(), cv::noArray(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-14));
  // A point X_a in A's frame is turn^T X_a in B's.
  std::vector<cv::Point3d> in_b;
  for (const cv::Point2d& r : rays_a) {
    const Eigen::Vector3d p = turn.transpose() * Eigen::Vector3d(r.x, r.y, 1.0);
    in_b.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<cv::Point2d> pixels_b;
  cv::projectPoints(in_b, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), k, dist, pixels_b);

  const cv::Mat depth_a = RenderDepth(world, app, CameraRays(kCamera), pose_a, 2);
  int matched = 0;
  for (size_t i = 0; i < pixels_a.size(); ++i) {
    const int x = static_cast<int>(pixels_a[i].x), y = static_cast<int>(pixels_a[i].y);
    const cv::Vec2f f = flow.at<cv::Vec2f>(y, x);
    const cv::Point2d& b = pixels_b[i];
    const bool inside = b.x >= 0.5 && b.y >= 0.5 && b.x < kCamera.width - 1.5 &&
                        b.y < kCamera.height - 1.5;  // clear of the border by a pixel
    if (std::isnan(f[0])) {
      // Only sky and water (nothing to see) or a match outside B have no correspondence.
      if (inside) {
        EXPECT_LE(depth_a.at<float>(y, x), 0.0f)
            << "(" << x << ", " << y << ") is a surface seen in both images";
      }
      continue;
    }
    if (!inside) continue;
    EXPECT_NEAR(x + f[0], b.x, 2e-3) << "(" << x << ", " << y << ")";
    EXPECT_NEAR(y + f[1], b.y, 2e-3) << "(" << x << ", " << y << ")";
    ++matched;
  }
  EXPECT_GT(matched, static_cast<int>(pixels_a.size()) / 5);  // the shore fills the view
}

}  // namespace
}  // namespace rivage::sim
