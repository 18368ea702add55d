// The seasonal model changes what it should (leaves, water, light) and keeps what it should
// (the structure: a feature match rate between two dates of the same place is far above
// that between different places).
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/sim/renderer.h"
#include "core/sim/truth_flow.h"
#include "tests/core/sim/sim_test_util.h"

namespace rivage::sim {
namespace {

using testing::Day;
using testing::ShorePose;
using testing::TestWorld;

TEST(SimSeason, CalendarOfTheLake) {
  const Appearance jan = MakeAppearance(1, Day(2014, 1, 6), 12, 0);
  const Appearance may = MakeAppearance(1, Day(2014, 5, 2), 12, 0);
  const Appearance jul = MakeAppearance(1, Day(2014, 7, 15), 12, 0);
  const Appearance oct = MakeAppearance(1, Day(2014, 10, 20), 12, 0);
  EXPECT_EQ(jan.day_of_year, 5);
  EXPECT_LT(jan.foliage, 0.01);
  EXPECT_GT(jul.foliage, 0.99);
  EXPECT_GT(may.foliage, 0.2);
  EXPECT_GT(oct.autumn, 0.9);
  EXPECT_LT(jul.autumn, 0.01);
  EXPECT_GT(jul.water_level_z, jan.water_level_z + 0.2);  // higher in July (paper 5.4, 6.5)
  EXPECT_GT(jul.sun_direction.z(), jan.sun_direction.z() + 0.5);
  // At noon the sun is due south; in the morning east of south.
  EXPECT_LT(jul.sun_direction.y(), 0);
  EXPECT_NEAR(jul.sun_direction.x(), 0, 0.05);
  EXPECT_GT(MakeAppearance(1, Day(2014, 7, 15), 9, 0).sun_direction.x(), 0.3);
}

// Fraction of pixels whose surface is the same (depth within 1 cm) in two renders.
double SameSurface(const cv::Mat& a, const cv::Mat& b) {
  int same = 0, surface = 0;
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) {
      const float za = a.at<float>(y, x), zb = b.at<float>(y, x);
      if (za <= 0 && zb <= 0) continue;
      ++surface;
      same += za > 0 && zb > 0 && std::abs(za - zb) < 0.01;
    }
  return static_cast<double>(same) / surface;
}

TEST(SimSeason, LeavesComeAndGoStructureStays) {
  const World& world = TestWorld();
  const CameraRays rays(CameraModel::SymphonyAxis().Scaled(0.25));
  const Rigid3d pose = ShorePose(world, world.tiny_start() + 80.0);
  auto depth = [&](int y, int m, int d) {
    return RenderDepth(world, MakeAppearance(7, Day(y, m, d), 12, 0), rays, pose, 2);
  };
  const cv::Mat june = depth(2014, 6, 10), august = depth(2014, 8, 20), january = depth(2014, 1, 6);
  EXPECT_GT(SameSurface(june, august), 0.97);  // full leaf both times (and no change here)
  const double winter = SameSurface(june, january);
  EXPECT_LT(winter, 0.9);  // the canopies are gone...
  EXPECT_GT(winter, 0.2);  // ...the banks, trunks, rocks and buildings stay
}

// Each change edits the world: some present geometry within its radius differs between a
// day before all changes and one after.
void ExpectEditsOfTheWorld(const World& world, long before, long after) {
  for (const WorldChange& c : world.changes()) {
    EXPECT_GT(c.day, before);
    EXPECT_LE(c.day, after);
    const Appearance a = MakeAppearance(7, before, 12, 0), b = MakeAppearance(7, after, 12, 0);
    int differs = 0;
    for (const Primitive& p : world.primitives()) {
      const Eigen::Vector3d centre = (p.box_min + p.box_max) / 2;
      if ((centre - c.position).norm() > c.radius + 6.0) continue;
      differs += world.Present(p, a) != world.Present(p, b);
    }
    EXPECT_GT(differs, 0) << c.id << " " << c.kind;
  }
}

TEST(SimSeason, RecordedChangesAreEditsOfTheWorld) {
  const World& world = TestWorld();
  ASSERT_EQ(world.changes().size(), static_cast<size_t>(World::kNumChanges));
  ExpectEditsOfTheWorld(world, Day(2014, 6, 16), Day(2014, 7, 7));
}

TEST(SimSeason, ExtraChangesArePlantedAlongTheShore) {
  WorldOptions o;
  o.seed = 7;
  o.extra_changes = 10;
  o.change_days = ChangeDays({{2014, 6, 16}, {2014, 7, 7}}, World::kNumChanges + 10);
  const World world(o);
  ASSERT_EQ(world.changes().size(), 16u);
  ExpectEditsOfTheWorld(world, Day(2014, 6, 16), Day(2014, 7, 7));
  // The six recorded ones stay where they were; the extra ones are at the water's edge or low
  // on the bank, more than 4 m apart (one every 9 m along the path), two of each kind.
  std::map<std::string, int> kinds;
  for (int k = 0; k < 16; ++k) {
    const WorldChange& c = world.changes()[k];
    EXPECT_EQ(c.id, k + 1);
    if (k < World::kNumChanges) {
      EXPECT_LT((c.position - TestWorld().changes()[k].position).norm(), 1e-9) << c.id;
      continue;
    }
    ++kinds[c.kind];
    EXPECT_GT(world.LandDistance(c.position.x(), c.position.y()), -1.0) << c.id;
    EXPECT_LT(world.LandDistance(c.position.x(), c.position.y()), 5.0) << c.id;
    if (k > World::kNumChanges) {
      const Eigen::Vector3d d = c.position - world.changes()[k - 1].position;
      EXPECT_GT(d.head<2>().norm(), 4.0) << c.id;
    }
  }
  EXPECT_EQ(kinds, (std::map<std::string, int>{{"fallen_tree", 2},
                                               {"new_object", 2},
                                               {"removed_object", 2},
                                               {"vegetation_growth", 2},
                                               {"vegetation_loss", 2}}));
}

// ORB matches of a pair on the shore (where the renders have depth: water and sky excluded,
// as the pipeline's shore mask does) that pass the ratio test.
struct Matches {
  std::vector<cv::Point2f> a, b;
  size_t keypoints_a = 0;
};

Matches MatchOrb(const cv::Mat& a, const cv::Mat& depth_a, const cv::Mat& b,
                 const cv::Mat& depth_b) {
  cv::Ptr<cv::ORB> orb = cv::ORB::create(1500);
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db, ga, gb;
  cv::cvtColor(a, ga, cv::COLOR_BGR2GRAY);
  cv::cvtColor(b, gb, cv::COLOR_BGR2GRAY);
  orb->detectAndCompute(ga, depth_a > 0, ka, da);
  orb->detectAndCompute(gb, depth_b > 0, kb, db);
  Matches m;
  m.keypoints_a = ka.size();
  if (ka.size() < 50 || kb.size() < 50) return m;
  cv::BFMatcher matcher(cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(da, db, knn, 2);
  for (const auto& k : knn) {
    if (k.size() < 2 || k[0].distance > 0.8 * k[1].distance) continue;
    m.a.push_back(ka[k[0].queryIdx].pt);
    m.b.push_back(kb[k[0].trainIdx].pt);
  }
  return m;
}

// Matches that an epipolar geometry explains (RANSAC, 2 px): an upper bound on the correct
// ones, since chance matches fit some fundamental matrix too.
double EpipolarRate(const Matches& m) {
  if (m.a.size() < 8) return 0.0;
  std::vector<uchar> inliers;
  cv::findFundamentalMat(m.a, m.b, cv::FM_RANSAC, 2.0, 0.999, inliers);
  int n = 0;
  for (uchar i : inliers) n += i;
  return static_cast<double>(n) / m.keypoints_a;
}

// Matches within 3 px of the true correspondence: the correct ones.
double TrueRate(const Matches& m, const cv::Mat& flow) {
  int n = 0;
  for (size_t i = 0; i < m.a.size(); ++i) {
    const cv::Vec2f f = flow.at<cv::Vec2f>(static_cast<int>(std::lround(m.a[i].y)),
                                           static_cast<int>(std::lround(m.a[i].x)));
    if (!std::isnan(f[0]) &&
        std::hypot(m.a[i].x + f[0] - m.b[i].x, m.a[i].y + f[1] - m.b[i].y) < 3.0)
      ++n;
  }
  return static_cast<double>(n) / std::max<size_t>(1, m.keypoints_a);
}

TEST(SimSeason, SamePlaceMatchesAcrossDatesDifferentPlacesDoNot) {
  const World& world = TestWorld();
  const CameraRays rays(CameraModel::SymphonyAxis());
  RenderOptions options;
  auto image = [&](double s, double lateral, const Appearance& app) {
    RenderedFrame f;
    RenderFrame(world, app, rays, ShorePose(world, s, lateral), 3.0, options, &f);
    return f;
  };
  const double s = world.tiny_start() + 20.0;
  const Appearance june_app = MakeAppearance(7, Day(2014, 6, 16), 11.0, 0.1);
  const Appearance september_app =
      MakeAppearance(7, Day(2014, 9, 10), 15.0, 0.7);  // other light, other sky
  const RenderedFrame june = image(s, 0.0, june_app);
  // Another date, the boat half a metre off and a metre further on.
  const RenderedFrame september = image(s + 1.0, 0.5, september_app);
  const RenderedFrame elsewhere = image(s + 350.0, 0.5, september_app);
  const cv::Mat truth =
      TrueCorrespondence(world, CameraModel::SymphonyAxis(), june_app, ShorePose(world, s),
                         september_app, ShorePose(world, s + 1.0, 0.5));
  // Correct matches at the same place, against (at most) the chance ones elsewhere.
  const double same =
      TrueRate(MatchOrb(june.image, june.depth, september.image, september.depth), truth);
  const double different =
      EpipolarRate(MatchOrb(june.image, june.depth, elsewhere.image, elsewhere.depth));
  EXPECT_GT(same, 0.025) << "other place " << different;
  EXPECT_GT(same, 3.0 * different) << "same place " << same << ", other place " << different;
}

}  // namespace
}  // namespace rivage::sim
