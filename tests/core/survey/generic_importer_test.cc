#include "core/survey/generic_importer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/survey/survey_loader.h"
#include "core/util/error.h"
#include "tests/support/diagnostics.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using testing::TempDir;

TEST(GenericImporter, MetricPositionsWithDegrees) {
  TempDir dir;
  dir.Write("boat/survey.csv",
            "t,image,x,y,yaw_deg,pan_deg,tilt_deg\n"
            "0.0,img/a.jpg,1.0,2.0,90,90,10\n"
            "0.5,img/b.jpg,1.5,2.0,90,90,10\n");
  dir.Write("boat/img/a.jpg", "x");
  dir.Write(
      "boat/camera.txt",
      "# my camera\nwidth = 640\nheight = 480\nfx = 500\nfy = 500\ncx = 320\ncy = 240\nk1 = 0\n");
  ImportReport report;
  const Survey survey = LoadSurvey(dir / "boat", &report);
  ASSERT_EQ(survey.frames.size(), 2u);
  EXPECT_NEAR(survey.frames[0].theta, M_PI / 2, 1e-12);
  EXPECT_NEAR(survey.frames[0].pan, M_PI / 2, 1e-12);
  EXPECT_EQ(survey.camera.width, 640);
  EXPECT_DOUBLE_EQ(survey.camera.fx, 500);
  EXPECT_EQ(report.images_found, 1);
  EXPECT_EQ(report.images_missing, 1);
  EXPECT_TRUE(survey.frames[0].valid());
  EXPECT_FALSE(survey.frames[1].has_image());
}

TEST(GenericImporter, LatLonBecomesLocalUtmMetres) {
  TempDir dir;
  dir.Write("s/survey.csv",
            "t,image,lat,lon,yaw\n"
            "0,a.jpg,49.103938,6.217547,0\n"
            "1,b.jpg,49.103938,6.217685,0\n");
  ImportReport report;
  const Survey survey = ImportGenericSurvey(dir / "s", GenericImportOptions(), &report);
  ASSERT_EQ(survey.frames.size(), 2u);
  EXPECT_EQ(survey.origin.utm_zone, 32);
  // 0.000138 degrees of longitude at 49.1 N is about 10 m east.
  EXPECT_NEAR(survey.frames[1].x - survey.frames[0].x, 10.05, 0.1);
  // Grid north differs from true north by ~2.1 degrees this far west of zone 32's meridian.
  EXPECT_NEAR(survey.frames[1].y - survey.frames[0].y, -0.37, 0.03);
  EXPECT_NEAR(survey.origin.easting + survey.frames[0].x, 296919.5, 1.0);
}

TEST(GenericImporter, BadValuesNameLineAndColumn) {
  TempDir dir;
  dir.Write("s/survey.csv", "t,image,x,y\n0,a.jpg,1,2\n1,b.jpg,nan,2\n2,c.jpg,1\n");
  ImportReport report;
  const Survey survey = ImportGenericSurvey(dir / "s", GenericImportOptions(), &report);
  EXPECT_EQ(survey.frames.size(), 1u);
  EXPECT_EQ(report.rejected, 2);
  const auto& errors = report.diagnostics.errors();
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].line, 3);
  EXPECT_NE(errors[0].message.find("'x'"), std::string::npos);
  EXPECT_EQ(errors[1].line, 4);
  EXPECT_NE(errors[1].message.find("'y'"), std::string::npos);
}

TEST(GenericImporter, MissingColumnsAreAnError) {
  TempDir dir;
  dir.Write("s/survey.csv", "time,image,x\n0,a.jpg,1\n");
  ImportReport report;
  try {
    ImportGenericSurvey(dir / "s", GenericImportOptions(), &report);
    FAIL();
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("survey.csv:1"), std::string::npos) << message;
    EXPECT_NE(message.find(" t"), std::string::npos) << message;
  }
}

bool Has(const std::vector<Diagnostic>& list, int line, const std::string& fragment) {
  return testing::HasDiagnostic(list, line, fragment);
}

TEST(GenericImporter, WithoutCameraTxtUsesTheAxisAndSaysSo) {
  TempDir dir;
  dir.Write("boat/survey.csv", "t,image,x,y,yaw,pan,tilt\n0,a.jpg,1,2,0,1.57,0.2\n");
  ImportReport report;
  const Survey survey = LoadSurvey(dir / "boat", &report);
  EXPECT_EQ(survey.camera.width, CameraModel::SymphonyAxis().width);
  EXPECT_DOUBLE_EQ(survey.camera.fx, CameraModel::SymphonyAxis().fx);
  ASSERT_EQ(report.diagnostics.warnings().size(), 1u);
  EXPECT_EQ(
      report.diagnostics.warnings()[0].ToString(),
      dir / "boat/camera.txt" + ": warning: no camera.txt: assuming the Axis P5512-E intrinsics");
}

TEST(GenericImporter, DuplicatesBomAndImplausibleValuesAreReported) {
  TempDir dir;
  dir.Write("boat/camera.txt", "\xEF\xBB\xBFwidth = 1e30\nheight = 480\n");
  dir.Write("boat/survey.csv",
            "\xEF\xBB\xBFt,image,seq,x,y,yaw,pan,tilt\n"
            "0,a.jpg,1,1,2,0,1.57,0.2\n"
            "1,a.jpg,2,1,2,0,1.57,0.2\n"  // the same image again
            "2,b.jpg,1,1,2,0,1.57,0.2\n"  // the same seq again
            "3,c.jpg,3,1e300,2,0,1.57,0.2\n"
            "4,d.jpg,1e300,1,2,0,1.57,0.2\n");
  ImportReport report;
  const Survey survey = LoadSurvey(dir / "boat", &report);
  EXPECT_EQ(survey.frames.size(), 1u);
  EXPECT_EQ(report.rows, 5) << "the BOM once made the header unreadable";
  const auto& errors = report.diagnostics.errors();
  EXPECT_TRUE(Has(errors, 3, "duplicate image a.jpg (also on line 2)"));
  EXPECT_TRUE(Has(errors, 4, "duplicate seq 1 (also on line 2)"));
  EXPECT_TRUE(Has(errors, 5, "position 1e+300, 2 is beyond"));
  EXPECT_TRUE(Has(errors, 6, "column 'seq' is not an image number"));
  EXPECT_TRUE(Has(report.diagnostics.warnings(), 0, "implausible camera intrinsics"));
  EXPECT_EQ(survey.camera.width, 704);

  dir.Write("geo/survey.csv", "t,image,lat,lon,yaw,pan,tilt\n0,a.jpg,91,6.1,0,1.57,0.2\n");
  ImportReport geo;
  EXPECT_TRUE(LoadSurvey(dir / "geo", &geo).frames.empty());
  EXPECT_TRUE(Has(geo.diagnostics.errors(), 2, "lat, lon 91, 6.1 is not a place on Earth"));

  // A row a quarter of the Earth away from the first (found by the fuzzer): the first row's UTM
  // zone cannot map it (the projection diverges: x was -inf, y NaN).
  dir.Write("far/survey.csv",
            "t,image,lat,lon,yaw,pan,tilt\n"
            "0,a.jpg,0.5,6.17,0,1.57,0.2\n"
            "1,b.jpg,0,99,0,1.57,0.2\n");
  ImportReport far;
  const Survey far_survey = LoadSurvey(dir / "far", &far);
  ASSERT_EQ(far_survey.frames.size(), 1u);
  EXPECT_TRUE(std::isfinite(far_survey.frames[0].x));
  EXPECT_TRUE(Has(far.diagnostics.errors(), 3,
                  "lat, lon 0, 99 is too far from the survey's first position (UTM zone 32)"));
}

TEST(SurveyLoader, RejectsFoldersOfNeitherFormat) {
  TempDir dir;
  dir.Write("x/notes.txt", "");
  ImportReport report;
  EXPECT_THROW(LoadSurvey(dir / "x", &report), Error);
}

}  // namespace
}  // namespace rivage
