#include "core/survey/symphony_importer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <opencv2/core.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include "core/util/error.h"
#include "tests/support/diagnostics.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using testing::TempDir;

const char* kHeader = "%t_sec,seq,x,y,theta,pan,tilt,fx,fy,cx,cy,width,height,omega,battery,rc\n";
std::string Row(double t, int seq, double x = 296869.3, double y = 5442697.5,
                double pan = 1.569978) {
  char buf[256];
  std::snprintf(
      buf, sizeof(buf),
      "%.3f,%d.000000,%.3f,%.3f,-1.9,%.6f,0.199948,759.308012,690.43984,370.91545,250.909693,"
      "704.0,480.0,0.01,15.6,1.0\n",
      t, seq, x, y, pan);
  return buf;
}

using testing::HasDiagnostic;

TEST(SymphonyImporter, ReadsTheRealExcerpt) {
  ImportReport report;
  const Survey survey =
      ImportSymphonySurvey(testing::SymphonySample(), SymphonyImportOptions(), &report);
  EXPECT_EQ(survey.id, "140106");
  ASSERT_TRUE(survey.date);
  EXPECT_EQ(survey.date->ToIso(), "2014-01-06");
  EXPECT_EQ(report.rows, 421);
  EXPECT_EQ(survey.frames.size(), 421u);
  EXPECT_EQ(report.rejected, 0);
  EXPECT_EQ(report.images_found, 7);
  EXPECT_EQ(report.images_missing, 414);
  EXPECT_TRUE(report.diagnostics.errors().empty());
  // Images 5783..5789 are the ones present.
  for (const Frame& f : survey.frames)
    EXPECT_EQ(f.has_image(), f.seq >= 5783 && f.seq <= 5789) << f.seq;
  const Frame& first = survey.frames.front();
  EXPECT_EQ(first.image, "0005/0783.jpg");
  EXPECT_NEAR(first.x, 296869.354620 - kSymphonyOriginEasting, 1e-3);
  EXPECT_NEAR(survey.camera.fx, 759.308012, 1e-6);
  EXPECT_EQ(survey.camera.width, 704);
}

TEST(SymphonyImporter, ImagePathSplitsTheSequenceNumber) {
  EXPECT_EQ(SymphonyImagePath(5783), "0005/0783.jpg");
  EXPECT_EQ(SymphonyImagePath(41007), "0041/0007.jpg");
  EXPECT_EQ(SymphonyImagePath(12), "0000/0012.jpg");
}

TEST(SymphonyImporter, MalformedRowsAreReportedWithFileAndLine) {
  const std::string text = std::string(kHeader) + Row(1.0, 1) +
                           "2.0,2.0,296869.3,not-a-number,-1.9,1.569978,0.199948,759.3,690.4,370.9,"
                           "250.9,704,480,0.01,15.6,1\n" +
                           "3.0,3.0,296869.3\n" + Row(4.0, 4, NAN) + "%comment mid-file\n" +
                           Row(5.0, 5) + "6.0,6.5,1,1,1,1,1,1,1,1,1,1,1,1\n" +
                           "6.1,6.0,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1\n";
  Survey survey;
  ImportReport report;
  ParseSymphonyCsv(text, "s/image_auxilliary.csv", SymphonyImportOptions(), &survey, &report);
  EXPECT_EQ(report.rows, 7);
  EXPECT_EQ(report.rejected, 5);
  ASSERT_EQ(survey.frames.size(), 2u);
  const auto& errors = report.diagnostics.errors();
  EXPECT_TRUE(HasDiagnostic(errors, 3, "column 4 (y) is not a number: 'not-a-number'"));
  EXPECT_TRUE(HasDiagnostic(errors, 4, "found 3"));
  EXPECT_TRUE(HasDiagnostic(errors, 5, "column 3 (x) is not finite"));
  EXPECT_TRUE(HasDiagnostic(errors, 8, "seq"));
  EXPECT_TRUE(HasDiagnostic(errors, 9, "found 17"));
  for (const Diagnostic& d : errors) EXPECT_EQ(d.file, "s/image_auxilliary.csv");
  EXPECT_EQ(errors.front().ToString().rfind("s/image_auxilliary.csv:3: error: ", 0), 0u);
}

TEST(SymphonyImporter, FlagsButKeepsUnusableFrames) {
  const std::string text = std::string(kHeader) + Row(1.0, 1, 10, 20) + Row(2.0, 2, 10, 20) +
                           Row(3.0, 3, 11, 20, 0.7) + Row(2.5, 4, 12, 20);
  Survey survey;
  ImportReport report;
  ParseSymphonyCsv(text, "x.csv", SymphonyImportOptions(), &survey, &report);
  ASSERT_EQ(survey.frames.size(), 4u);
  EXPECT_TRUE(survey.frames[0].valid());
  EXPECT_EQ(survey.frames[1].flags, kFlagGpsRepeat);
  EXPECT_EQ(survey.frames[2].flags, kFlagCameraMoving);
  EXPECT_EQ(survey.frames[3].flags, kFlagTimeNotMonotonic);
  EXPECT_TRUE(HasDiagnostic(report.diagnostics.warnings(), 5, "not after"));
}

TEST(SymphonyImporter, AcceptsFourteenColumnsAndTheOtherSpelling) {
  TempDir dir;
  dir.Write("150101/image_auxiliary.csv", std::string(kHeader) +
                                              "1.0,1000.0,296869.3,5442697.5,0.1,-1.569978,0."
                                              "199948,759.3,690.4,370.9,250.9,704,480,0.02\n");
  dir.Write("150101/0001/0000.jpg", "jpeg bytes are not decoded at import");
  ImportReport report;
  const Survey survey = ImportSymphonySurvey(dir / "150101", SymphonyImportOptions(), &report);
  ASSERT_EQ(survey.frames.size(), 1u);
  EXPECT_TRUE(survey.frames[0].valid());
  EXPECT_EQ(report.images_found, 1);
  EXPECT_DOUBLE_EQ(survey.frames[0].omega, 0.02);
}

TEST(SymphonyImporter, MissingFolderOrCsvNamesThePath) {
  TempDir dir;
  ImportReport report;
  try {
    ImportSymphonySurvey(dir / "nope", SymphonyImportOptions(), &report);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(dir / "nope"), std::string::npos);
  }
  dir.Write("140101/readme.txt", "no csv");
  try {
    ImportSymphonySurvey(dir / "140101", SymphonyImportOptions(), &report);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("image_auxilliary.csv"), std::string::npos);
  }
}

TEST(SymphonyImporter, TruncatedFileKeepsEveryCompleteRow) {
  std::string text = std::string(kHeader) + Row(1.0, 1) + Row(2.0, 2);
  text += Row(3.0, 3).substr(0, 30);  // cut mid-row, no newline
  Survey survey;
  ImportReport report;
  ParseSymphonyCsv(text, "t.csv", SymphonyImportOptions(), &survey, &report);
  EXPECT_EQ(survey.frames.size(), 2u);
  EXPECT_EQ(report.rejected, 1);
  EXPECT_TRUE(HasDiagnostic(report.diagnostics.errors(), 4, "expected 14 to 16"));
}

TEST(SymphonyImporter, DuplicateSeqIsRejectedNamingBothLines) {
  const std::string text = std::string(kHeader) + Row(1.0, 5) + Row(2.0, 6) + Row(3.0, 5);
  Survey survey;
  ImportReport report;
  ParseSymphonyCsv(text, "d.csv", SymphonyImportOptions(), &survey, &report);
  EXPECT_EQ(survey.frames.size(), 2u);  // once 3: one image used twice by SLAM
  EXPECT_EQ(report.rejected_counts["duplicate_seq"], 1);
  EXPECT_TRUE(HasDiagnostic(report.diagnostics.errors(), 4,
                            "duplicate seq 5 (also on line 2): two rows for one image"));
}

TEST(SymphonyImporter, ByteOrderMarkBeforeTheHeaderIsIgnored) {
  TempDir dir;
  dir.Write("140101/image_auxilliary.csv", "\xEF\xBB\xBF" + std::string(kHeader) + Row(1.0, 1));
  ImportReport report;
  const Survey survey = ImportSymphonySurvey(dir / "140101", SymphonyImportOptions(), &report);
  EXPECT_EQ(report.rows, 1);  // the header was once a bad data row
  EXPECT_FALSE(report.diagnostics.HasErrors());
  Survey direct;
  ImportReport direct_report;
  ParseSymphonyCsv("\xEF\xBB\xBF" + std::string(kHeader) + Row(1.0, 1), "b.csv",
                   SymphonyImportOptions(), &direct, &direct_report);
  EXPECT_EQ(direct.frames.size(), 1u);
  EXPECT_FALSE(direct_report.diagnostics.HasErrors());
}

TEST(SymphonyImporter, ImplausibleCameraAndPositionAreNotAccepted) {
  std::string text = std::string(kHeader) +
                     "1.0,1.000000,296869.3,5442697.5,-1.9,1.569978,0.199948,759.3,690.4,370.9,"
                     "250.9,1e9,1e9,0.01,15.6,1.0\n" +
                     "2.0,2.000000,1e308,5442697.5,-1.9,1.569978,0.199948,759.3,690.4,370.9,"
                     "250.9,704,480,0.01,15.6,1.0\n" +
                     Row(3.0, 3);
  Survey survey;
  ImportReport report;
  ParseSymphonyCsv(text, "c.csv", SymphonyImportOptions(), &survey, &report);
  EXPECT_EQ(survey.camera.width, 704) << "1e9 replaced by the Axis defaults";
  EXPECT_TRUE(HasDiagnostic(report.diagnostics.warnings(), 2,
                            "implausible camera intrinsics (image size 1e+09x1e+09 is not whole "
                            "pixels in [1, 16384])"));
  EXPECT_EQ(survey.frames.size(), 2u);
  EXPECT_EQ(report.rejected_counts["implausible_position"], 1);
  EXPECT_TRUE(HasDiagnostic(report.diagnostics.errors(), 3, "position 1e+308, 5.4427e+06"));
}

TEST(SymphonyImporter, RunawayLineIsRefusedAfterReadingLittle) {
  TempDir dir;
  dir.Write("140101/image_auxilliary.csv", std::string(kHeader) + std::string(1 << 20, 'x'));
  ImportReport report;
  try {
    ImportSymphonySurvey(dir / "140101", SymphonyImportOptions(), &report);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), dir / "140101/image_auxilliary.csv" +
                                         ":2: line longer than 65536 bytes: not a text table");
  }
}

TEST(SymphonyImporter, FolderThatIsNotAFolderSaysWhatItIs) {
  TempDir dir;
  dir.Write("file", "x");
  ::mkfifo((dir / "fifo").c_str(), 0644);
  ::symlink((dir / "loop").c_str(), (dir / "loop").c_str());
  const std::pair<std::string, std::string> cases[] = {{"file", "a file, not a folder"},
                                                       {"fifo", "a FIFO, not a folder"},
                                                       {"loop", "a loop of symbolic links"},
                                                       {"none", "no such folder"}};
  for (const auto& [name, why] : cases) {
    ImportReport report;
    try {
      ImportSymphonySurvey(dir / name, SymphonyImportOptions(), &report);
      ADD_FAILURE() << name;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), dir / name + ": " + why + " (a survey is a folder)");
    }
  }
}

TEST(SymphonyImporter, FormatRoundTrip) {
  ImportReport report;
  const Survey survey =
      ImportSymphonySurvey(testing::SymphonySample(), SymphonyImportOptions(), &report);
  Survey back;
  ImportReport back_report;
  ParseSymphonyCsv(FormatSymphonyCsv(survey), "rt.csv", SymphonyImportOptions(), &back,
                   &back_report);
  ASSERT_EQ(back.frames.size(), survey.frames.size());
  for (size_t i = 0; i < survey.frames.size(); ++i) {
    EXPECT_EQ(back.frames[i].seq, survey.frames[i].seq);
    EXPECT_NEAR(back.frames[i].x, survey.frames[i].x, 1e-5);
    EXPECT_NEAR(back.frames[i].theta, survey.frames[i].theta, 1e-6);
  }
}

}  // namespace
}  // namespace rivage

#include "core/survey/frame_image.h"
#include "core/util/image_io.h"

namespace rivage {
namespace {

TEST(FrameImages, CorruptAndTruncatedJpegsAreNamedAndFlagged) {
  TempDir dir;
  std::string csv = kHeader;
  for (int i = 0; i < 3; ++i) csv += Row(1.0 + i, i, 10 + i, 20);
  dir.Write("140101/image_auxilliary.csv", csv);
  const std::string good = testing::SymphonySample() + "/0005/0783.jpg";
  std::ifstream in(good, std::ios::binary);
  const std::string jpeg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  dir.Write("140101/0000/0000.jpg", jpeg);
  dir.Write("140101/0000/0001.jpg", "this is not an image");
  dir.Write("140101/0000/0002.jpg", jpeg.substr(0, jpeg.size() / 2));
  ImportReport report;
  Survey survey = ImportSymphonySurvey(dir / "140101", SymphonyImportOptions(), &report);
  EXPECT_EQ(report.images_found, 3);
  EXPECT_EQ(VerifyFrameImages(&survey, &report), 2);
  EXPECT_EQ(report.images_found, 1);
  EXPECT_EQ(report.images_missing, 2);
  EXPECT_TRUE(survey.frames[0].has_image());
  EXPECT_FALSE(survey.frames[1].has_image());
  bool named_bad = false, named_truncated = false;
  for (const Diagnostic& d : report.diagnostics.warnings()) {
    named_bad |=
        d.file == dir / "140101/0000/0001.jpg" && d.message.find("line 3") != std::string::npos;
    named_truncated |=
        d.file == dir / "140101/0000/0002.jpg" && d.message.find("truncated") != std::string::npos;
  }
  EXPECT_TRUE(named_bad);
  EXPECT_TRUE(named_truncated);
  // Decoding: the good one loads, a bad one throws naming its file.
  EXPECT_EQ(LoadFrameImage(survey, survey.frames[0]).cols, 704);
  survey.frames[1].flags = 0;
  try {
    LoadFrameImage(survey, survey.frames[1]);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("0001.jpg"), std::string::npos);
  }
}

TEST(FrameImages, ImagesOfAnotherAspectThanTheCameraAreUnusable) {
  TempDir dir;
  std::string csv = kHeader;
  for (int i = 0; i < 3; ++i) csv += Row(1.0 + i, i, 10 + i, 20);  // camera 704 x 480
  dir.Write("140101/image_auxilliary.csv", csv);
  std::filesystem::create_directories(dir / "140101/0000");
  cv::Mat grey(240, 352, CV_8UC1, cv::Scalar(90));
  WriteImage(dir / "140101/0000/0000.jpg", grey);  // half size: at scale
  WriteImage(dir / "140101/0000/0001.jpg", cv::Mat(100, 100, CV_8UC1, cv::Scalar(9)));  // square
  ImportReport report;
  Survey survey = ImportSymphonySurvey(dir / "140101", SymphonyImportOptions(), &report);
  EXPECT_EQ(VerifyFrameImages(&survey, &report), 1);
  EXPECT_TRUE(survey.frames[0].has_image());
  EXPECT_FALSE(survey.frames[1].has_image());
  EXPECT_TRUE(HasDiagnostic(report.diagnostics.warnings(), 0,
                            "image is 352x240 but the camera is 704x480: used at scale"));
  EXPECT_TRUE(HasDiagnostic(report.diagnostics.warnings(), 0,
                            "image is 100x100 but the camera is 704x480, another aspect ratio"));
  // One summary, with the verified count.
  int summaries = 0;
  for (const Diagnostic& d : report.diagnostics.warnings())
    summaries += d.message == "2 of 3 images are missing or unreadable";
  EXPECT_EQ(summaries, 1);
}

}  // namespace
}  // namespace rivage
