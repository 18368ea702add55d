#include "widgets/common/time_cursor.h"

#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QComboBox>
#include <QSlider>

#include "tests/support/qt_app.h"
#include "widgets/common/survey_model.h"
#include "widgets/plots/survey_plot.h"
#include "widgets/timeline/survey_timeline.h"
#include "widgets/viewers/frame_view.h"

namespace rivage {
namespace {

SurveySet TwoSurveys() {
  SurveySet set;
  for (const char* id : {"140106", "140314"}) {
    Survey survey;
    survey.id = id;
    survey.date = DateFromSurveyId(id);
    survey.root = "/nonexistent";
    for (int i = 0; i < 20; ++i) {
      Frame f;
      f.t = 1000.0 + i * 0.5;
      f.seq = 100 + i;
      f.x = i;
      f.image = "0000/0" + std::to_string(100 + i) + ".jpg";
      f.flags = kFlagImageMissing;
      survey.frames.push_back(f);
    }
    set.surveys.push_back(survey);
    set.reports.emplace_back();
  }
  return set;
}

TEST(TimeCursor, EmitsOnlyOnChange) {
  testing::App();
  TimeCursor cursor;
  int count = 0;
  QObject::connect(&cursor, &TimeCursor::changed, [&] { ++count; });
  cursor.setCurrent(0, 3);
  cursor.setCurrent(0, 3);
  cursor.setFrame(4);
  EXPECT_EQ(count, 2);
  EXPECT_EQ(cursor.frame(), 4);
}

TEST(TimeCursor, TimelineViewerAndPlotFollowIt) {
  testing::App();
  SurveyModel model;
  TimeCursor cursor;
  SurveyTimeline timeline(&model, &cursor);
  FrameView viewer(&model, &cursor);
  SurveyPlot plot(&model, &cursor);
  model.setSurveys(TwoSurveys(), "test");
  cursor.setCurrent(1, 7);
  EXPECT_EQ(timeline.surveyBox()->currentIndex(), 1);
  EXPECT_EQ(timeline.slider()->value(), 7);
  EXPECT_EQ(timeline.slider()->maximum(), 19);
  EXPECT_TRUE(timeline.frameText().contains("107")) << timeline.frameText().toStdString();
  EXPECT_TRUE(viewer.status().contains("Image missing")) << viewer.status().toStdString();
  EXPECT_TRUE(viewer.status().contains("0107.jpg"));
  EXPECT_EQ(plot.headingPointCount(), 20);

  // Moving the slider moves the cursor, and everything else with it.
  timeline.slider()->setValue(12);
  EXPECT_EQ(cursor.frame(), 12);
  EXPECT_TRUE(viewer.status().contains("0112.jpg"));
  timeline.surveyBox()->setCurrentIndex(0);
  EXPECT_EQ(cursor.survey(), 0);
}

TEST(TimeCursor, HoldsTheCurrentPairToo) {
  TimeCursor cursor;
  EXPECT_EQ(cursor.comparison(), 0);
  EXPECT_EQ(cursor.pair(), -1);
  int signals_seen = 0;
  QObject::connect(&cursor, &TimeCursor::pairChanged, [&](qint64 c, int k) {
    ++signals_seen;
    EXPECT_EQ(c, 3);
    EXPECT_EQ(k, 5);
  });
  cursor.setPair(3, 5);
  cursor.setPair(3, 5);  // unchanged: no signal
  EXPECT_EQ(signals_seen, 1);
  EXPECT_EQ(cursor.pair(), 5);
}

}  // namespace
}  // namespace rivage
