// The commands end to end as a user chains them, each checked against an independent truth:
// simulate writes surveys that info reads (--json keys, --verify-images), truth-flow writes
// the simulator's true correspondence, slam's files read back through the workstation's
// reader agree with its report and with the simulator's truth, and a generic survey without
// camera.txt is read with the Axis camera and says so.
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/flow/flo_io.h"
#include "core/geometry/landmark_class.h"
#include "core/sim/truth_flow.h"
#include "core/sim/truth_io.h"
#include "core/slam/slam_result_reader.h"
#include "core/survey/symphony_importer.h"
#include "core/util/file.h"
#include "tests/support/run_process.h"
#include "tests/support/shared_test_data.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using nlohmann::json;
using testing::BinaryPath;
using testing::RunProcess;
using testing::TempDir;

std::string Cli() { return BinaryPath("rivage-cli"); }

// One simulated survey for the whole suite (tiny preset, one date, a frame every 2 s), made
// by the command once per build of this binary (SharedTestData) and copied for each test.
class CliEndToEnd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const std::string shared =
        testing::SharedTestData("simulated-140616", [](const std::string& d) {
          const auto r = RunProcess(Cli() + " simulate --out " + d + "/surveys" +
                                    " --preset tiny --dates 2014-06-16 --fps 0.5 --seed 9 2>&1");
          WriteTextFile(d + "/simulate.txt", std::to_string(r.exit_code) + "\n" + r.output);
        });
    const std::string run = ReadTextFile(shared + "/simulate.txt");
    simulate_code_ = std::stoi(run);
    simulate_output_ = run.substr(run.find('\n') + 1);
    if (simulate_code_ == 0) testing::CopySharedTestData(shared + "/surveys", dir_->path());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  void SetUp() override { ASSERT_EQ(simulate_code_, 0) << simulate_output_; }
  static std::string Survey() { return *dir_ / "140616"; }

  static TempDir* dir_;
  static int simulate_code_;
  static std::string simulate_output_;
};
TempDir* CliEndToEnd::dir_ = nullptr;
int CliEndToEnd::simulate_code_ = -1;
std::string CliEndToEnd::simulate_output_;

TEST_F(CliEndToEnd, SimulatedSurveyIsWholeAndInfoJsonHasEveryDocumentedKey) {
  EXPECT_TRUE(std::filesystem::exists(Survey() + "/.rivage-complete"));
  const SurveyTruth truth = LoadSurveyTruth(Survey());
  const auto r = RunProcess(Cli() + " info " + Survey() + " --json --verify-images");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json info = json::parse(r.output.substr(r.output.find('{')));
  for (const char* key : {"id", "date", "rows", "frames", "rejected", "images_found",
                          "images_missing", "flagged", "camera", "origin", "warnings", "errors"})
    EXPECT_TRUE(info.contains(key)) << key << " missing from " << r.output;
  EXPECT_EQ(info["id"].get<std::string>(), "140616");
  EXPECT_EQ(info["date"].get<std::string>(), "2014-06-16");
  // Every frame the simulator rendered is there, with its image, verified decodable.
  EXPECT_EQ(info["rows"].get<size_t>(), truth.poses.size());
  EXPECT_EQ(info["frames"].get<size_t>(), truth.poses.size());
  EXPECT_EQ(info["images_found"].get<size_t>(), truth.poses.size());
  EXPECT_EQ(info["images_missing"].get<int>(), 0);
  EXPECT_EQ(info["rejected"].get<int>(), 0);
  EXPECT_TRUE(info["errors"].empty()) << r.output;
  EXPECT_TRUE(info["warnings"].empty()) << r.output;
  EXPECT_EQ(info["camera"]["width"].get<int>(), 352);  // the tiny preset renders at half size
  EXPECT_EQ(info["camera"]["height"].get<int>(), 240);

  // --verify-images names a broken image: the truth is the one file this test broke.
  TempDir copy;
  std::filesystem::copy(Survey(), copy / "140616", std::filesystem::copy_options::recursive);
  const std::string victim = copy / "140616" + "/" + SymphonyImagePath(truth.poses[3].seq);
  std::filesystem::resize_file(victim, 300);
  const auto broken = RunProcess(Cli() + " info " + (copy / "140616") + " --json --verify-images");
  const json b = json::parse(broken.output.substr(broken.output.find('{')));
  // One warning naming the image and its CSV line (row 4 of the data: line 5), one summary.
  ASSERT_EQ(b["warnings"].size(), 2u) << broken.output;
  EXPECT_EQ(b["warnings"][0]["file"].get<std::string>(), victim);
  EXPECT_NE(b["warnings"][0]["message"].get<std::string>().find("truncated JPEG"),
            std::string::npos);
  EXPECT_NE(b["warnings"][0]["message"].get<std::string>().find("line 5)"), std::string::npos);
  EXPECT_EQ(b["warnings"][1]["message"].get<std::string>(),
            "1 of " + std::to_string(truth.poses.size()) + " images are missing or unreadable");
  EXPECT_EQ(b["images_found"].get<size_t>(), truth.poses.size() - 1);
  EXPECT_EQ(b["flagged"]["total"].get<int>(), 1) << broken.output;
}

TEST_F(CliEndToEnd, TruthFlowCommandWritesTheSimulatorsTrueCorrespondence) {
  const SurveyTruth truth = LoadSurveyTruth(Survey());
  ASSERT_GT(truth.poses.size(), 12u);
  const seq_t a = truth.poses[10].seq, b = truth.poses[11].seq;
  const std::string out = *dir_ / "truth.flo";
  const auto r = RunProcess(Cli() + " truth-flow " + Survey() + " " + std::to_string(a) + " " +
                            Survey() + " " + std::to_string(b) + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat written = flow::ReadFlo(out);
  const cv::Mat expected = sim::TrueFlowBetweenSurveys(Survey(), a, Survey(), b);
  ASSERT_EQ(written.size(), expected.size());
  int known = 0, differ = 0;
  for (int y = 0; y < written.rows; ++y)
    for (int x = 0; x < written.cols; ++x) {
      const cv::Vec2f w = written.at<cv::Vec2f>(y, x), e = expected.at<cv::Vec2f>(y, x);
      // .flo marks "unknown" with a huge value (Middlebury's convention) or NaN.
      const bool w_unknown = !std::isfinite(w[0]) || std::abs(w[0]) > 1e9f;
      if (w_unknown != std::isnan(e[0])) {
        ++differ;
      } else if (!w_unknown) {
        ++known;
        differ += w != e;
      }
    }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(known, written.rows * written.cols / 5);
  // A seq the survey does not have is a failure naming it, and writes nothing.
  const auto bad = RunProcess(Cli() + " truth-flow " + Survey() + " 1 " + Survey() + " " +
                              std::to_string(b) + " --out " + (*dir_ / "bad.flo"));
  EXPECT_EQ(bad.exit_code, 3) << bad.output;
  EXPECT_NE(bad.output.find("seq 1"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(*dir_ / "bad.flo"));
}

TEST_F(CliEndToEnd, SlamFilesReadBackByTheWorkstationAgreeWithReportAndTruth) {
  const std::string out = *dir_ / "slam";
  const auto r = RunProcess(Cli() + " slam " + Survey() + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const json report = json::parse(testing::ReadBytes(out + "/report.json"));
  // The workstation's reader (core/slam/slam_result_reader), not the writer's code.
  const slam::SlamMap map = slam::ReadSlamMap(out);
  ASSERT_EQ(map.poses.size(), report["frames_used"].get<size_t>());
  EXPECT_EQ(map.landmarks.size(), report["landmarks"].get<size_t>());
  ASSERT_GT(map.landmarks.size(), 50u);
  // Positions against the simulator's truth, recomputed from what was read.
  const SurveyTruth truth = LoadSurveyTruth(Survey());
  double pos2 = 0, gps2 = 0;
  int matched = 0, observations = 0;
  for (const slam::SlamPoseRow& p : map.poses) {
    const int i = truth.FindSeq(p.seq);
    ASSERT_GE(i, 0) << "seq " << p.seq << " is not a simulated frame";
    const TruthPose& t = truth.poses[i];
    pos2 += std::pow(p.position.x() - t.boat_x, 2) + std::pow(p.position.y() - t.boat_y, 2);
    gps2 += std::pow(p.gps_x - t.boat_x, 2) + std::pow(p.gps_y - t.boat_y, 2);
    observations += p.observations;
    ++matched;
  }
  const double rmse = std::sqrt(pos2 / matched), gps_rmse = std::sqrt(gps2 / matched);
  EXPECT_NEAR(rmse, report["position_rmse_m"].get<double>(), 0.01);
  EXPECT_NEAR(gps_rmse, report["gps_rmse_m"].get<double>(), 0.01);
  EXPECT_LT(rmse, gps_rmse) << "SLAM must beat the GPS it started from";
  EXPECT_EQ(observations, report["observations"].get<int>());
  EXPECT_NEAR(map.MeanReprojectionAfter(), report["reproj_after_px"].get<double>(), 0.01);
  // Landmark classes as counted in the report, and every observed landmark id is a track.
  std::map<std::string, int> classes;
  for (const slam::SlamLandmarkRow& l : map.landmarks) ++classes[LandmarkClassName(l.cls)];
  for (const auto& [name, count] : report["landmark_classes"].items())
    EXPECT_EQ(classes[name], count.get<int>()) << name;
  std::set<int64_t> ids;
  for (const slam::SlamLandmarkRow& l : map.landmarks) ids.insert(l.id);
  int observed_landmarks = 0;
  for (const auto& [seq, landmarks] : slam::ReadSlamObservations(out))
    for (int64_t id : landmarks) observed_landmarks += ids.count(id);
  // tracks.csv keeps the observations the optimisation dropped as outliers too.
  EXPECT_EQ(observed_landmarks, observations + report["outlier_observations"].get<int>());
}

// An image cut short in the survey: slam still runs on the others, names the image and exits 1
// (done, but some input rejected); the report counts it.
TEST_F(CliEndToEnd, SlamNamesAnUnreadableImageAndExitsOne) {
  TempDir copy;
  std::filesystem::copy(Survey(), copy / "140616", std::filesystem::copy_options::recursive);
  const SurveyTruth truth = LoadSurveyTruth(Survey());
  const std::string image = SymphonyImagePath(truth.poses[5].seq);
  std::filesystem::resize_file(copy / "140616" + "/" + image, 400);
  const auto r = RunProcess(Cli() + " slam " + (copy / "140616") + " --out " + (copy / "slam"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("skipped unreadable image"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(image), std::string::npos) << r.output;
  const json report = json::parse(testing::ReadBytes(copy / "slam/report.json"));
  EXPECT_EQ(report["images_unreadable"].get<int>(), 1);
  // The frame keeps its sensor pose but contributes no observation.
  const slam::SlamMap map = slam::ReadSlamMap(copy / "slam");
  int observations_of_cut_frame = -1;
  for (const slam::SlamPoseRow& p : map.poses)
    if (p.seq == truth.poses[5].seq) observations_of_cut_frame = p.observations;
  EXPECT_EQ(observations_of_cut_frame, 0);
  EXPECT_GT(map.landmarks.size(), 50u);
}

TEST(CliGeneric, SurveyWithoutCameraTxtUsesTheAxisAndSaysSo) {
  TempDir dir;
  const std::string sample = testing::SymphonySample();
  std::filesystem::create_directories(dir / "boat/img");
  std::filesystem::copy_file(sample + "/0005/0783.jpg", dir / "boat/img/a.jpg");
  std::filesystem::copy_file(sample + "/0005/0784.jpg", dir / "boat/img/b.jpg");
  dir.Write("boat/survey.csv",
            "t,image,x,y,yaw,pan,tilt\n"
            "0,img/a.jpg,1,2,0,1.57,0.2\n"
            "1,img/b.jpg,1.4,2,0,1.57,0.2\n");
  const auto r = RunProcess(Cli() + " info " + (dir / "boat") + " --json --verify-images");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json info = json::parse(r.output.substr(r.output.find('{')));
  EXPECT_EQ(info["frames"].get<int>(), 2);
  EXPECT_EQ(info["images_found"].get<int>(), 2);
  EXPECT_EQ(info["camera"]["width"].get<int>(), 704);  // the Axis P5512-E as calibrated
  EXPECT_EQ(info["camera"]["height"].get<int>(), 480);
  EXPECT_NEAR(info["camera"]["fx"].get<double>(), 759.308012, 1e-6);
  ASSERT_EQ(info["warnings"].size(), 1u) << r.output;
  EXPECT_EQ(info["warnings"][0]["file"].get<std::string>(), dir / "boat/camera.txt");
  EXPECT_NE(info["warnings"][0]["message"].get<std::string>().find("Axis P5512-E"),
            std::string::npos);
}

}  // namespace
}  // namespace rivage
