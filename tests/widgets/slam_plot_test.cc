#include "widgets/plots/slam_plot.h"

#include <gtest/gtest.h>

#include <qcustomplot.h>

#include "tests/support/qt_app.h"
#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"

namespace rivage {
namespace {

SurveySet Surveys(int n) {
  SurveySet set;
  for (int i = 0; i < n; ++i) {
    Survey s;
    s.id = "14010" + std::to_string(i + 1);
    Frame f;
    s.frames.push_back(f);
    set.surveys.push_back(s);
    set.reports.emplace_back();
  }
  return set;
}

std::unique_ptr<slam::SlamMap> Slam(double before, double after, int frames) {
  auto map = std::make_unique<slam::SlamMap>();
  for (int i = 0; i < frames; ++i) {
    slam::SlamPoseRow p;
    p.t = i;
    p.observations = 10;
    p.reproj_before_px = before;
    p.reproj_after_px = after;
    map->poses.push_back(p);
  }
  return map;
}

TEST(SlamPlot, BarsForSurveysWithSlamAndFramesOfTheCurrentOne) {
  testing::App();
  SurveyModel model;
  TimeCursor cursor;
  SlamPlot plot(&model, &cursor);
  std::vector<std::unique_ptr<slam::SlamMap>> slam;
  slam.push_back(Slam(14.0, 3.0, 5));
  slam.push_back(nullptr);  // the second survey has no SLAM results
  slam.push_back(Slam(12.0, 2.5, 8));
  model.setSurveys(Surveys(3), "test", std::move(slam));
  EXPECT_EQ(plot.surveyCount(), 2);
  cursor.setCurrent(2, 0);
  EXPECT_EQ(plot.framesPlot()->graph(0)->dataCount(), 8);
  EXPECT_DOUBLE_EQ(plot.framesPlot()->graph(1)->data()->at(0)->value, 2.5);
  cursor.setCurrent(1, 0);
  EXPECT_EQ(plot.framesPlot()->graph(0)->dataCount(), 0);
  // The bars' values are the surveys' means, before above after.
  const auto bars = plot.surveysPlot()->plottable(0);
  ASSERT_NE(bars, nullptr);
  EXPECT_GT(plot.surveysPlot()->yAxis->range().upper, 14.0);
}

}  // namespace
}  // namespace rivage
