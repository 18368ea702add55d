#include "core/cover/view_set.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/cover/view_set_io.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "tests/support/temp_dir.h"

namespace rivage::cover {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A distortion-free camera with a 90-degree horizontal field of view (45 degrees each side).
CameraModel WideCamera() {
  CameraModel c;
  c.width = 100;
  c.height = 80;
  c.fx = c.fy = 50.0;
  c.cx = 49.5;
  c.cy = 39.5;
  c.k1 = c.k2 = c.p1 = c.p2 = c.k3 = 0.0;
  return c;
}

// A boat heading east along y = y0 from x = 0, camera to starboard (looking south), one
// frame every `step` metres; seqs from `first_seq`.
Survey StraightSurvey(const std::string& id, int frames, double step, double y0 = 0.0,
                      seq_t first_seq = 100) {
  Survey s;
  s.id = id;
  s.camera = WideCamera();
  for (int i = 0; i < frames; ++i) {
    Frame f;
    f.seq = first_seq + i;
    f.t = i;
    f.x = i * step;
    f.y = y0;
    f.theta = 0.0;
    f.pan = kPi / 2;
    f.tilt = 0.2;
    s.frames.push_back(f);
  }
  return s;
}

// Frame i of A with frame i of B.
align::Alignment SameIndex(const Survey& a, const Survey& b) {
  align::Alignment al;
  for (size_t i = 0; i < std::min(a.frames.size(), b.frames.size()); ++i)
    al.matches.push_back({a.frames[i].seq, b.frames[i].seq, 0.0});
  return al;
}

// SLAM shore landmarks every 0.25 m along y = y_shore, x in [x0, x1].
slam::SlamMap ShoreLine(double y_shore, double x0, double x1) {
  slam::SlamMap m;
  int64_t id = 0;
  for (double x = x0; x <= x1; x += 0.25)
    m.landmarks.push_back({id++, {x, y_shore, 1.0}, LandmarkClass::kShore});
  m.landmarks.push_back({id++, {0.0, y_shore + 0.5, -2.0}, LandmarkClass::kWater});  // never shore
  return m;
}

TEST(ViewSetGeometry, ArcOfRadiusDAndThicknessEpsilonInsideTheFieldOfView) {
  const Survey s = StraightSurvey("A", 1, 1.0);
  const CameraFootprint fp = FootprintOf(s, s.frames[0], nullptr);
  EXPECT_NEAR(fp.axis.x(), 0.0, 1e-9);  // starboard of an eastward boat: south
  EXPECT_NEAR(fp.axis.y(), -1.0, 1e-9);
  const ViewSetOptions o;
  // On the shore line 10 m south: seen while within 11 m (|x| <= 4.58) and 45 degrees.
  for (double x = -8; x <= 8; x += 0.05)
    EXPECT_EQ(OnArc(fp, {x, -10.0}, o), std::hypot(x, 10.0) <= 11.0) << x;
  // 9.5 m south: the inner radius 9 m never cuts it, the outer one at |x| = 5.55 m.
  for (double x = -8; x <= 8; x += 0.05)
    EXPECT_EQ(OnArc(fp, {x, -9.5}, o), std::hypot(x, 9.5) <= 11.0) << x;
  EXPECT_FALSE(OnArc(fp, {0.0, -8.9}, o));   // inside the arc
  EXPECT_FALSE(OnArc(fp, {0.0, -11.1}, o));  // beyond it
  EXPECT_FALSE(OnArc(fp, {0.0, 10.0}, o));   // behind the camera
  // At radius 10: 40 degrees off the axis is in view, 50 degrees is not (either side).
  for (double sign : {-1.0, 1.0}) {
    const auto at = [&](double deg) {
      const double r = deg * kPi / 180;
      return Eigen::Vector2d(sign * 10 * std::sin(r), -10 * std::cos(r));
    };
    EXPECT_TRUE(OnArc(fp, at(40), o));
    EXPECT_FALSE(OnArc(fp, at(50), o));
  }
}

TEST(ViewSetGeometry, ThePosesSeeTheShoreCellsAtDPlusMinusEpsilon) {
  const Survey a = StraightSurvey("A", 1, 1.0);
  const slam::SlamMap shore = ShoreLine(-10.0, -30.0, 30.0);
  const ViewSet vs =
      SelectViewSet(a, &shore, a, &shore, SameIndex(a, a), ViewSetOptions(), nullptr);
  ASSERT_EQ(vs.pairs.size(), 1u);
  EXPECT_EQ(vs.shore_source_a, "slam");
  double min_x = 1e9, max_x = -1e9;
  int seen = 0;
  for (const ShoreCell& c : vs.shore) {
    if (!c.seen_by_a) continue;
    ++seen;
    // Cell centres of the 1-m cells holding the line y = -10.
    EXPECT_LE(std::abs(c.center.y() + 10.0), 1.0);
    EXPECT_LE(std::abs(std::hypot(c.center.x(), c.center.y()) - 10.0), 1.0 + 1e-9);
    min_x = std::min(min_x, c.center.x());
    max_x = std::max(max_x, c.center.x());
    EXPECT_TRUE(c.covered);
  }
  // The arc crosses about 9 m of the line (|x| <= 4.6 m on the line, a little more for
  // centres half a cell off it).
  EXPECT_GE(seen, 8);
  EXPECT_LE(min_x, -3.5);
  EXPECT_GE(max_x, 3.5);
  EXPECT_GE(min_x, -5.6);
  EXPECT_LE(max_x, 5.6);
  EXPECT_EQ(vs.coverage, 1.0);
}

TEST(ViewSet, CoversAStraightShoreWithAFewViews) {
  // 100 m of shore, a frame every 0.5 m, B's frames 0.25 m behind A's; without SLAM the shore
  // is the line 10 m out. A pair sees ~11 m of it: no cover has fewer views than the
  // coverable cells over the largest pair's, and greedy stays within 1.5 times that bound.
  const Survey a = StraightSurvey("A", 201, 0.5);
  Survey b = StraightSurvey("B", 201, 0.5, 0.0, 5000);
  for (Frame& f : b.frames) f.x -= 0.25;
  const ViewSet vs =
      SelectViewSet(a, nullptr, b, nullptr, SameIndex(a, b), ViewSetOptions(), nullptr);
  EXPECT_EQ(vs.candidates, 201);
  EXPECT_EQ(vs.rejected.Total(), 0);
  EXPECT_EQ(vs.shore_source_b, "poses");
  EXPECT_EQ(vs.coverage, 1.0);
  EXPECT_GT(vs.covisible_cells, 100);
  EXPECT_EQ(vs.covered_cells, vs.covisible_cells);
  int largest = 0;
  for (const ViewPair& p : vs.pairs) largest = std::max(largest, p.cells);
  const int bound = (vs.covisible_cells + largest - 1) / largest;
  EXPECT_GE(static_cast<int>(vs.pairs.size()), bound);
  EXPECT_LE(vs.pairs.size(), 1.5 * bound);
  for (size_t i = 1; i < vs.pairs.size(); ++i) EXPECT_LT(vs.pairs[i - 1].a_seq, vs.pairs[i].a_seq);
  for (const ViewPair& p : vs.pairs) {
    EXPECT_EQ(p.b_seq, p.a_seq + 4900);
    EXPECT_GT(p.new_cells, 0);
    EXPECT_LE(p.new_cells, p.cells);
  }
}

TEST(ViewSet, CoverageCountsTheCoVisibleShoreOnly) {
  // B covers only the first half of A's route: the second half of the shore is seen by A
  // alone and is not to be covered; a pair can only cover what its two images both see.
  const Survey a = StraightSurvey("A", 201, 0.5);
  const Survey b = StraightSurvey("B", 101, 0.5, 0.0, 5000);
  align::Alignment al = SameIndex(a, b);
  // The aligned frames of the first quarter are dropped: co-visible, but no pair to show it.
  al.matches.erase(al.matches.begin(), al.matches.begin() + 50);
  const ViewSet vs = SelectViewSet(a, nullptr, b, nullptr, al, ViewSetOptions(), nullptr);
  int only_a = 0;
  for (const ShoreCell& c : vs.shore) {
    only_a += c.seen_by_a && !c.seen_by_b;
    EXPECT_FALSE(c.covered && !(c.seen_by_a && c.seen_by_b));
  }
  EXPECT_GT(only_a, 40);
  EXPECT_GT(vs.coverage, 0.4);
  EXPECT_LT(vs.coverage, 0.75);
  EXPECT_NEAR(vs.coverage, double(vs.covered_cells) / vs.covisible_cells, 1e-12);
}

TEST(ViewSet, SimilarViewFilter) {
  const Survey a = StraightSurvey("A", 1, 1.0);
  const slam::SlamMap shore = ShoreLine(-10.0, -30.0, 30.0);
  const auto run = [&](double dx, double dyaw_deg, const ViewSetOptions& o) {
    Survey b = StraightSurvey("B", 1, 1.0);
    b.frames[0].x = dx;
    b.frames[0].theta = dyaw_deg * kPi / 180;
    return SelectViewSet(a, &shore, b, &shore, SameIndex(a, b), o, nullptr);
  };
  ViewSetOptions o;
  // 6 m apart along the shore (> 5 m): not the same view; 4 m is.
  EXPECT_EQ(run(6.0, 0, o).rejected.far_positions, 1);
  EXPECT_EQ(run(4.0, 0, o).pairs.size(), 1u);
  // Same place, turned by 40 degrees: the axes meet the shore 6.8 m apart (> 5 m).
  const ViewSet turned = run(0.0, 40, o);
  EXPECT_EQ(turned.rejected.far_axes, 1);
  EXPECT_TRUE(turned.pairs.empty());
  EXPECT_EQ(turned.coverage, 0.0);  // co-visible cells exist, but no pair may show them
  EXPECT_GT(turned.covisible_cells, 0);
  // 10 degrees: 1.74 m; 15 degrees: 2.61 m. With a 2 m threshold the first only passes.
  o.max_axis_distance_m = 2.0;
  EXPECT_EQ(run(0.0, 10, o).pairs.size(), 1u);
  EXPECT_EQ(run(0.0, 15, o).rejected.far_axes, 1);
}

TEST(ViewSet, RejectsMovingCamerasBlurAndMissingImagesPerReason) {
  Survey a = StraightSurvey("A", 40, 0.5);
  Survey b = StraightSurvey("B", 40, 0.5, 0.0, 5000);
  a.frames[1].flags |= kFlagCameraMoving;
  b.frames[2].flags |= kFlagTiltUnset;
  a.frames[3].omega = 0.2;
  b.frames[4].omega = -0.11;
  b.frames[5].flags |= kFlagImageMissing;
  a.frames[6].flags |= kFlagGpsRepeat;  // a stale GPS reading does not spoil the image
  align::Alignment al = SameIndex(a, b);
  al.matches.push_back({999, 5000, 0.0});  // no frame 999 in A
  const ViewSet vs = SelectViewSet(a, nullptr, b, nullptr, al, ViewSetOptions(), nullptr);
  EXPECT_EQ(vs.candidates, 41);
  EXPECT_EQ(vs.rejected.camera_moving, 2);
  EXPECT_EQ(vs.rejected.motion_blur, 2);
  EXPECT_EQ(vs.rejected.image_missing, 1);
  EXPECT_EQ(vs.rejected.unknown_frame, 1);
  EXPECT_EQ(vs.rejected.far_positions + vs.rejected.far_axes + vs.rejected.no_common_shore, 0);
  EXPECT_EQ(vs.accepted, 41 - 6);
  for (const ViewPair& p : vs.pairs) {
    EXPECT_TRUE(p.a_frame < 1 || p.a_frame > 5) << p.a_frame;
  }
  // A stricter blur threshold rejects more; the options are checked.
  ViewSetOptions strict;
  strict.max_yaw_rate = 0.05;
  a.frames[10].omega = 0.06;
  EXPECT_EQ(SelectViewSet(a, nullptr, b, nullptr, al, strict, nullptr).rejected.motion_blur, 3);
  strict.max_yaw_rate = 0;
  EXPECT_THROW(SelectViewSet(a, nullptr, b, nullptr, al, strict, nullptr), Error);
}

TEST(ViewSet, AnAlignmentOfOtherSurveysIsAnError) {
  const Survey a = StraightSurvey("140616", 5, 0.5);
  const Survey b = StraightSurvey("140707", 5, 0.5);
  align::Alignment al;
  al.matches.push_back({1, 2, 0.0});
  try {
    SelectViewSet(a, nullptr, b, nullptr, al, ViewSetOptions(), nullptr);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "view set: none of the 1 pairs of the alignment names frames of surveys 140616 "
                 "and 140707 (wrong surveys?)");
  }
}

TEST(ViewSet, UsesTheSlamPosesOverTheSurveys) {
  // B's GPS is 8 m off to the north; its SLAM poses put it back on A's track.
  const Survey a = StraightSurvey("A", 40, 0.5);
  const Survey b = StraightSurvey("B", 40, 0.5, 8.0, 5000);
  slam::SlamMap slam_b = ShoreLine(-10.0, -30.0, 60.0);
  for (const Frame& f : b.frames) {
    slam::SlamPoseRow p;
    p.seq = f.seq;
    p.position = {f.x, 0.0, 0.0};
    p.yaw = 0.0;
    slam_b.poses.push_back(p);
  }
  const slam::SlamMap slam_a = ShoreLine(-10.0, -30.0, 60.0);
  const align::Alignment al = SameIndex(a, b);
  EXPECT_EQ(
      SelectViewSet(a, &slam_a, b, &slam_b, al, ViewSetOptions(), nullptr).rejected.far_positions,
      0);
  ViewSetOptions gps;
  gps.use_slam_poses = false;
  EXPECT_EQ(SelectViewSet(a, &slam_a, b, &slam_b, al, gps, nullptr).rejected.far_positions, 40);
}

TEST(ViewSet, StopsWhenCancelled) {
  const Survey a = StraightSurvey("A", 20, 0.5);
  Feedback feedback;
  feedback.Cancel();
  EXPECT_THROW(SelectViewSet(a, nullptr, a, nullptr, SameIndex(a, a), ViewSetOptions(), &feedback),
               Cancelled);
}

TEST(ViewSetIo, TheCsvReadsBackAsAnAlignmentAndTheReportNamesEveryCount) {
  const Survey a = StraightSurvey("140616", 60, 0.5);
  const Survey b = StraightSurvey("140707", 60, 0.5, 0.0, 5000);
  const ViewSet vs =
      SelectViewSet(a, nullptr, b, nullptr, SameIndex(a, b), ViewSetOptions(), nullptr);
  testing::TempDir dir;
  WriteViewSetCsv(dir / "viewset.csv", vs);
  const align::Alignment back = align::ReadAlignmentCsv(dir / "viewset.csv");
  ASSERT_EQ(back.matches.size(), vs.pairs.size());
  for (size_t i = 0; i < vs.pairs.size(); ++i) {
    EXPECT_EQ(back.matches[i].a_seq, vs.pairs[i].a_seq);
    EXPECT_EQ(back.matches[i].b_seq, vs.pairs[i].b_seq);
  }
  WriteShoreCellsCsv(dir / "shore.csv", vs);
  const std::string shore = ReadTextFile(dir / "shore.csv");
  EXPECT_EQ(shore.rfind("x,y,seen_by_a,seen_by_b,coverable,covered\n", 0), 0u);
  EXPECT_EQ(std::count(shore.begin(), shore.end(), '\n'), vs.shore_cells + 1);
  const std::string json = ViewSetReportJson(vs, ViewSetOptions(), a.id, b.id);
  for (const char* key : {"\"candidates\": 60,", "\"selected\": ", "\"time_s\": ",
                          "\"far_axes\": 0,", "\"a\": \"140616\""})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
  const auto parsed = nlohmann::json::parse(json);
  EXPECT_EQ(parsed["coverage"].get<double>(), 1.0) << json;
  EXPECT_EQ(parsed["options"]["shore_distance_m"].get<double>(), 10.0) << json;
}

}  // namespace
}  // namespace rivage::cover
