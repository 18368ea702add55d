#include "widgets/map/trajectory_map_view.h"

#include <gtest/gtest.h>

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
