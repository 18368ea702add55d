#include "core/survey/survey_set.h"

#include <gtest/gtest.h>

#include "core/util/error.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using testing::TempDir;

std::string Csv(double t) {
  return "%t_sec,seq,x,y,theta,pan,tilt,fx,fy,cx,cy,width,height,omega\n" + std::to_string(t) +
         ",1.0,296869.3,5442697.5,0.1,1.569978,0.199948,759.3,690.4,370.9,250.9,704,480,0.0\n";
}

TEST(SurveySet, SortsSurveysByDateAndReportsBrokenOnes) {
  TempDir dir;
  dir.Write("140301/image_auxilliary.csv", Csv(3));
  dir.Write("131120/image_auxilliary.csv", Csv(1));
  dir.Write("140106/image_auxilliary.csv", Csv(2));
  dir.Write("notes/readme.txt", "not a survey");
  const SurveySet set = LoadSurveySet(dir.path());
  ASSERT_EQ(set.surveys.size(), 3u);
  EXPECT_EQ(set.surveys[0].id, "131120");
  EXPECT_EQ(set.surveys[1].id, "140106");
  EXPECT_EQ(set.surveys[2].id, "140301");
  EXPECT_EQ(set.reports.size(), 3u);
}

TEST(SurveySet, SingleSurveyFolder) {
  const SurveySet set = LoadSurveySet(testing::SymphonySample());
  ASSERT_EQ(set.surveys.size(), 1u);
  EXPECT_EQ(set.surveys[0].frames.size(), 421u);
}

TEST(SurveySet, EmptyFolderIsAnError) {
  TempDir dir;
  EXPECT_THROW(LoadSurveySet(dir.path()), Error);
}

}  // namespace
}  // namespace rivage
