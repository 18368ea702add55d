#include "widgets/map/trajectory_map_view.h"

#include <gtest/gtest.h>

#include <memory>
#include <utility>
#include <vector>

#include <QElapsedTimer>
#include <QImage>
#include <QMouseEvent>

#include "tests/support/qt_app.h"
#include "widgets/common/survey_model.h"
#include "widgets/common/survey_palette.h"
#include "widgets/common/time_cursor.h"

namespace rivage {
namespace {

// A survey sailing due east along y = 0 for 100 m.
SurveySet EastwardSurvey() {
  SurveySet set;
  Survey survey;
  survey.id = "140601";
  for (int i = 0; i <= 100; ++i) {
    Frame f;
    f.t = i;
    f.seq = i;
    f.x = i - 50.0;
    f.y = 0.0;
    f.theta = 0.0;
    f.pan = M_PI / 2;
    survey.frames.push_back(f);
  }
  set.surveys.push_back(survey);
  set.reports.emplace_back();
  return set;
}

bool Near(const QColor& a, const QColor& b, int tolerance = 40) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

QImage RenderAndGrab(TrajectoryMapView& view) {
  view.resize(600, 400);
  view.show();
  QElapsedTimer timer;
  timer.start();
  while (view.framesRendered() < 2 && timer.elapsed() < 10000) {
    view.update();
    QApplication::processEvents(QEventLoop::AllEvents, 50);
  }
  // The widget paints VTK's image and, over it, the cursor ray.
  return view.grab().toImage();
}

TEST(TrajectoryMapView, DrawsTheTrajectoryWhereItIs) {
  testing::App();
  SurveyModel model;
  TimeCursor cursor;
  TrajectoryMapView view(&model, &cursor);
  model.setSurveys(EastwardSurvey(), "test");
  const QImage image = RenderAndGrab(view);
  ASSERT_GE(view.framesRendered(), 1);
  ASSERT_FALSE(image.isNull());
  const QColor colour = SurveyColor(0);
  // North up, fitted: an east-west track is a horizontal band through the middle.
  int middle = 0, top = 0;
  int leftmost = image.width(), rightmost = -1;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      if (!Near(image.pixelColor(x, y), colour)) continue;
      if (std::abs(y - image.height() / 2) <= 6) {
        ++middle;
        leftmost = std::min(leftmost, x);
        rightmost = std::max(rightmost, x);
      } else if (y < image.height() / 3) {
        ++top;
      }
    }
  EXPECT_GT(middle, 400);
  EXPECT_EQ(top, 0);
  EXPECT_GT(rightmost - leftmost, image.width() * 0.7) << "track should span the view";
}

// The SLAM overlay: the optimised trajectory in the survey's colour over the dimmed GPS
// track, and the landmarks coloured by class, each where its coordinates put it (north up).
TEST(TrajectoryMapView, SlamOverlayDrawsTheOptimisedTrackAndLandmarksWhereTheyAre) {
  testing::App();
  SurveyModel model;
  TimeCursor cursor;
  TrajectoryMapView view(&model, &cursor);
  auto map = std::make_unique<slam::SlamMap>();
  for (int i = 0; i <= 100; i += 2) {
    slam::SlamPoseRow pose;
    pose.seq = i;
    pose.position = Eigen::Vector3d(i - 50.0, 8.0, 0.0);  // 8 m north of the GPS track
    map->poses.push_back(pose);
    map->landmarks.push_back({i, Eigen::Vector3d(i - 50.0, 20.0, 0.0), LandmarkClass::kWater});
    map->landmarks.push_back(
        {1000 + i, Eigen::Vector3d(i - 50.0, -18.0, 1.0), LandmarkClass::kShore});
  }
  std::vector<std::unique_ptr<slam::SlamMap>> maps;
  maps.push_back(std::move(map));
  model.setSurveys(EastwardSurvey(), "test", std::move(maps));
  const QImage image = RenderAndGrab(view);
  ASSERT_FALSE(image.isNull());
  // The mean row of each colour's pixels in the view's middle half (away from the legend).
  auto mean_row = [&](const QColor& colour, int tolerance, int* count) {
    double sum = 0;
    *count = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = image.width() / 4; x < image.width() * 3 / 4; ++x)
        if (Near(image.pixelColor(x, y), colour, tolerance)) {
          sum += y;
          ++*count;
        }
    return *count ? sum / *count : -1.0;
  };
  int optimised = 0, water = 0, shore = 0;
  const double y_optimised = mean_row(SurveyColor(0), 30, &optimised);
  const double y_water = mean_row(QColor(70, 130, 230), 12, &water);
  const double y_shore = mean_row(QColor(110, 210, 90), 12, &shore);
  ASSERT_GT(optimised, 100) << "no optimised trajectory drawn";
  ASSERT_GT(water, 10) << "no water landmarks drawn";
  ASSERT_GT(shore, 10) << "no shore landmarks drawn";
  // The dimmed GPS track: a thin line blended into the background, so found as whatever is
  // not background between the optimised track and the shore points.
  const QColor background = image.pixelColor(image.width() - 4, 4);
  double gps_sum = 0;
  int gps = 0;
  for (int y = static_cast<int>(y_optimised) + 4; y < static_cast<int>(y_shore) - 4; ++y)
    for (int x = image.width() / 4; x < image.width() * 3 / 4; ++x)
      if (!Near(image.pixelColor(x, y), background, 20)) {
        gps_sum += y;
        ++gps;
      }
  ASSERT_GT(gps, 100) << "no dimmed GPS track drawn";
  const double y_gps = gps_sum / gps;
  // North up: water (20 m) above the optimised track (8 m) above GPS (0 m) above shore.
  EXPECT_LT(y_water, y_optimised);
  EXPECT_LT(y_optimised, y_gps);
  EXPECT_LT(y_gps, y_shore);
  // Distances in proportion: 8 m between the tracks, 18 m from GPS to the shore points.
  EXPECT_NEAR((y_shore - y_gps) / (y_gps - y_optimised), 18.0 / 8.0, 0.35);
}

TEST(TrajectoryMapView, CursorRayFollowsTheTimeCursor) {
  testing::App();
  SurveyModel model;
  TimeCursor cursor;
  TrajectoryMapView view(&model, &cursor);
  model.setSurveys(EastwardSurvey(), "test");
  cursor.setCurrent(0, 50);  // at x = 0, looking starboard = south
  const QImage image = RenderAndGrab(view);
  // The white viewing ray goes down (south) from the track's middle.
  int below = 0, above = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = image.width() / 2 - 8; x <= image.width() / 2 + 8; ++x) {
      if (!Near(image.pixelColor(x, y), Qt::white, 30)) continue;
      if (y > image.height() / 2 + 8) ++below;
      if (y < image.height() / 2 - 8) ++above;
    }
  EXPECT_GT(below, 20);
  EXPECT_EQ(above, 0);
}

TEST(TrajectoryMapView, ClickingTheTrajectoryMovesTheCursorToTheNearestFrame) {
  testing::App();
  SurveyModel model;
  TimeCursor cursor;
  TrajectoryMapView view(&model, &cursor);
  model.setSurveys(EastwardSurvey(), "test");
  cursor.setCurrent(0, 0);
  RenderAndGrab(view);
  // Frame 80 is at x = 30 m: click 3 px off the track there.
  const QPointF at = view.toWidget(30.0, 0.0) + QPointF(0, 3);
  EXPECT_NEAR(view.toWorld(view.toWidget(12.5, -3.0)).x(), 12.5, 1e-6);
  QMouseEvent press(QEvent::MouseButtonPress, at, view.mapToGlobal(at), Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&view, &press);
  QMouseEvent release(QEvent::MouseButtonRelease, at, view.mapToGlobal(at), Qt::LeftButton,
                      Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(&view, &release);
  EXPECT_EQ(cursor.survey(), 0);
  EXPECT_EQ(cursor.frame(), 80);
  // Far from every track: nothing is picked.
  int s = -1, f = -1;
  EXPECT_FALSE(view.frameAt(view.toWidget(30.0, 40.0), &s, &f));
}

}  // namespace
}  // namespace rivage
