// The simulator end to end: surveys the importer reads whose true poses are the importer's
// pose of the true values, a sensor model as documented, and byte-identical output for a
// seed.
#include <dirent.h>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "core/sim/renderer.h"
#include "core/sim/trajectory.h"
#include "core/sim/truth_flow.h"
#include "core/sim/truth_io.h"
#include "core/survey/symphony_importer.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"
#include "tests/core/sim/sim_test_util.h"

namespace rivage::sim {
namespace {

using testing::MakeTempDir;
using testing::TestWorld;

SimulateOptions Small(uint64_t seed) {
  SimulateOptions o;
  o.preset = "tiny";
  o.seed = seed;
  o.tiny_length = 24.0;  // 60 s of boat at 0.4 m/s
  o.fps = 1.0;
  o.scale = 0.25;
  return o;
}

// Every file under dir (relative path -> bytes).
void ReadTree(const std::string& root, const std::string& rel,
              std::map<std::string, std::string>* out) {
  DIR* d = ::opendir(JoinPath(root, rel).c_str());
  ASSERT_NE(d, nullptr);
  while (const dirent* e = ::readdir(d)) {
    const std::string name = e->d_name;
    if (name == "." || name == "..") continue;
    const std::string path = rel.empty() ? name : rel + "/" + name;
    if (IsDirectory(JoinPath(root, path)))
      ReadTree(root, path, out);
    else
      (*out)[path] = ReadTextFile(JoinPath(root, path));
  }
  ::closedir(d);
}

TEST(Simulator, WritesSurveysTheImporterReadsWithTruePoses) {
  const std::string out = MakeTempDir();
  const SimulateResult result = Simulate(out, Small(3), nullptr);
  ASSERT_EQ(result.survey_dirs.size(), 2u);
  EXPECT_EQ(result.survey_dirs[0], JoinPath(out, "140616"));
  for (const std::string& dir : result.survey_dirs) {
    ImportReport report;
    const Survey survey = ImportSymphonySurvey(dir, SymphonyImportOptions(), &report);
    EXPECT_EQ(report.rejected, 0);
    EXPECT_EQ(report.images_missing, 0);
    EXPECT_GE(survey.frames.size(), 55u);
    EXPECT_EQ(survey.camera.width, 176);
    const SurveyTruth truth = LoadSurveyTruth(dir);
    ASSERT_EQ(truth.poses.size(), survey.frames.size());
    double gps_sq = 0;
    for (size_t i = 0; i < truth.poses.size(); ++i) {
      const TruthPose& p = truth.poses[i];
      const Frame& f = survey.frames[i];
      EXPECT_EQ(p.seq, f.seq);
      EXPECT_TRUE(f.valid()) << "the tiny preset looks at the shore all along";
      // The importer's pose of the true values is the truth.
      const Rigid3d mine = SymphonyWorldFromCamera(p.boat_x, p.boat_y, p.boat_yaw, p.pan, p.tilt);
      EXPECT_LT((mine.translation - p.world_from_camera.translation).norm(), 1e-5);
      EXPECT_LT(mine.rotation.angularDistance(p.world_from_camera.rotation), 1e-6);
      // The CSV holds the noisy measurements, not the truth.
      gps_sq += std::pow(f.x - p.boat_x, 2) + std::pow(f.y - p.boat_y, 2);
      EXPECT_LT(std::abs(WrapAngle(f.theta - p.boat_yaw)), 10.5 * M_PI / 180);
    }
    EXPECT_GT(std::sqrt(gps_sq / truth.poses.size()), 0.2);
    EXPECT_FALSE(LoadTruthPoints(dir).empty());
  }
  // The first survey is before every change, the second after.
  EXPECT_FALSE(LoadSurveyTruth(result.survey_dirs[0]).changes[0].in_effect);
  EXPECT_TRUE(LoadSurveyTruth(result.survey_dirs[1]).changes[0].in_effect);

  // Truth flow from the folders: the same answer as TrueCorrespondence on the world the
  // simulator was given (rebuilt here from the options, not from the folders), within a
  // survey and across the two dates (different appearance, a change in between).
  SimulateOptions given = Small(3);
  given.ApplyPreset();
  WorldOptions world_options;
  world_options.seed = given.seed;
  world_options.change_days = ChangeDays(given.dates);
  const World world(world_options);
  auto appearance = [&](const Date& date) {
    double hour = 0, overcast = 0;
    SurveyWeather(given.seed, date.DaysSinceEpoch(), &hour, &overcast);
    return MakeAppearance(given.seed, date.DaysSinceEpoch(), hour, overcast);
  };
  const SurveyTruth a = LoadSurveyTruth(result.survey_dirs[0]);
  const SurveyTruth b = LoadSurveyTruth(result.survey_dirs[1]);
  ImportReport import_report;
  const CameraModel camera =
      ImportSymphonySurvey(result.survey_dirs[0], SymphonyImportOptions(), &import_report).camera;
  struct Case {
    const SurveyTruth* truth_b;
    std::string dir_b;
    Date date_b;
    int ia, ib;
  };
  for (const Case& c : {Case{&a, result.survey_dirs[0], given.dates[0], 20, 21},
                        Case{&b, result.survey_dirs[1], given.dates[1], 20, 20}}) {
    const cv::Mat flow = TrueFlowBetweenSurveys(result.survey_dirs[0], a.poses[c.ia].seq, c.dir_b,
                                                c.truth_b->poses[c.ib].seq);
    const cv::Mat expected = TrueCorrespondence(
        world, camera, appearance(given.dates[0]), a.poses[c.ia].world_from_camera,
        appearance(c.date_b), c.truth_b->poses[c.ib].world_from_camera);
    ASSERT_EQ(flow.size(), expected.size());
    ASSERT_EQ(flow.cols, 176);
    int known = 0, disagree = 0;
    for (int y = 0; y < flow.rows; ++y)
      for (int x = 0; x < flow.cols; ++x) {
        const cv::Vec2f f = flow.at<cv::Vec2f>(y, x), e = expected.at<cv::Vec2f>(y, x);
        if (std::isnan(f[0]) != std::isnan(e[0])) {
          ++disagree;
        } else if (!std::isnan(f[0])) {
          ++known;
          disagree += std::abs(f[0] - e[0]) > 1e-3f || std::abs(f[1] - e[1]) > 1e-3f;
        }
      }
    EXPECT_EQ(disagree, 0) << c.dir_b;
    EXPECT_GT(known, flow.rows * flow.cols / 10) << c.dir_b;  // the surveys overlap
  }
  EXPECT_THROW(
      TrueFlowBetweenSurveys(result.survey_dirs[0], 999999, result.survey_dirs[1], a.poses[0].seq),
      Error);
}

TEST(Simulator, SameSeedSameBytesOtherSeedOtherWorld) {
  const std::string a = MakeTempDir(), b = MakeTempDir(), c = MakeTempDir();
  SimulateOptions o = Small(5);
  o.tiny_length = 20.0;
  o.fps = 0.5;
  Simulate(a, o, nullptr);
  o.render.threads = 3;  // the thread count must not change a byte
  Simulate(b, o, nullptr);
  o.seed = 6;
  Simulate(c, o, nullptr);
  std::map<std::string, std::string> ta, tb, tc;
  ReadTree(a, "", &ta);
  ReadTree(b, "", &tb);
  ReadTree(c, "", &tc);
  EXPECT_GT(ta.size(), 40u);
  EXPECT_TRUE(ta == tb);
  int same_images = 0;
  for (const auto& [path, bytes] : ta)
    same_images += EndsWith(path, ".jpg") && tc.count(path) && tc[path] == bytes;
  EXPECT_EQ(same_images, 0);
}

TEST(Simulator, SensorsOnlyRewritesTheReadingsAndNothingElse) {
  const std::string full = MakeTempDir(), other = MakeTempDir();
  SimulateOptions o = Small(5);
  o.tiny_length = 20.0;
  o.fps = 0.5;
  Simulate(full, o, nullptr);
  std::map<std::string, std::string> before, after, again;
  ReadTree(full, "", &before);
  // Another noise model: only image_auxilliary.csv changes (images come from true states).
  o.sensors_only = true;
  o.noise.compass_turn_gain_s = 4.0;
  o.noise.gps_sigma = 2.0;
  Simulate(full, o, nullptr);
  ReadTree(full, "", &after);
  ASSERT_EQ(before.size(), after.size());
  int changed = 0;
  for (const auto& [path, bytes] : before) {
    ASSERT_TRUE(after.count(path)) << path;
    if (after[path] == bytes) continue;
    EXPECT_TRUE(EndsWith(path, "image_auxilliary.csv")) << path;
    ++changed;
  }
  EXPECT_EQ(changed, 2);  // both surveys
  // Back to the first model: the same bytes as the full run.
  o.noise = SensorNoiseOptions();
  Simulate(full, o, nullptr);
  ReadTree(full, "", &again);
  EXPECT_TRUE(again == before);
  // Folders of another seed or none at all are refused.
  o.seed = 6;
  EXPECT_THROW(Simulate(full, o, nullptr), Error);
  EXPECT_THROW(Simulate(other, o, nullptr), Error);
}

TEST(Simulator, CompassDeviatesWithTheTurnsItIsSteeredThrough) {
  // No random compass error: what is left is the motor-current deviation alone.
  SensorNoiseOptions noise;
  noise.compass_sigma_deg = 0.0;
  std::vector<BoatState> states(1200);
  for (size_t i = 0; i < states.size(); ++i) {
    BoatState& s = states[i];
    s.t = i * kStateStep;
    // 0-40 s straight with the hull wobbling (yaw rate, no course change), 40-60 s a sharp
    // turn of 20 deg/s, then 60-120 s a gentle curve of 1 deg/s.
    s.omega = 0.02 * std::sin(s.t);
    s.course_rate = s.t < 40 ? 0.0 : s.t < 60 ? 20 * M_PI / 180 : 1 * M_PI / 180;
    s.omega += s.course_rate;
  }
  const std::vector<Measurement> readings = SimulateSensors(states, noise, 3);
  auto deviation_deg = [&](double t) {
    const size_t i = static_cast<size_t>(std::lround(t / kStateStep));
    return WrapAngle(readings[i].theta - states[i].yaw) * 180 / M_PI;
  };
  EXPECT_NEAR(deviation_deg(39.0), 0.0, 1e-9);   // the wobble draws no motor current
  EXPECT_NEAR(deviation_deg(59.0), 10.0, 1e-9);  // peak current: clipped at 10 deg
  EXPECT_NEAR(deviation_deg(119.0), 1.5, 0.05);  // 1.5 s x 1 deg/s
}

TEST(Simulator, SensorNoiseAsDocumented) {
  const World& world = TestWorld();
  const std::vector<RouteLeg> legs = {{&world.main_loop(), 0.0, 600.0}};
  const TrajectoryOptions trajectory;
  const std::vector<BoatState> states = SimulateBoat(legs, trajectory, 11);
  const std::vector<Measurement> readings = SimulateSensors(states, SensorNoiseOptions(), 11);
  ASSERT_EQ(states.size(), readings.size());
  EXPECT_NEAR(states.back().t, 600.0 / 0.4, 1.0);
  double exx = 0, eyy = 0, max_gps = 0, max_compass = 0, compass_sq = 0, bias = 0, white = 0;
  for (size_t i = 0; i < states.size(); ++i) {
    const double dx = readings[i].x - states[i].x, dy = readings[i].y - states[i].y;
    exx += dx * dx;
    eyy += dy * dy;
    max_gps = std::max(max_gps, std::hypot(dx, dy));
    const double compass = WrapAngle(readings[i].theta - states[i].yaw);
    max_compass = std::max(max_compass, std::abs(compass));
    compass_sq += compass * compass;
    bias += readings[i].omega - states[i].omega;
  }
  const double n = static_cast<double>(states.size());
  bias /= n;
  for (size_t i = 0; i < states.size(); ++i)
    white += std::pow(readings[i].omega - states[i].omega - bias, 2);
  const double sigma = std::sqrt((exx + eyy) / (2 * n));
  EXPECT_GT(sigma, 0.7);  // ~1 m per axis plus the biased stretches
  EXPECT_LT(sigma, 1.8);
  EXPECT_GT(max_gps, 2.0);  // peaks of a few metres
  EXPECT_LT(max_gps, 6.0);
  EXPECT_LT(max_compass, 10.0 * M_PI / 180 + 1e-9);
  // A typical error of a few degrees (not the 10 degrees of peak motor current).
  const double compass_rmse = std::sqrt(compass_sq / n);
  EXPECT_GT(compass_rmse, 1.0 * M_PI / 180);
  EXPECT_LT(compass_rmse, 3.5 * M_PI / 180);
  EXPECT_GT(max_compass, 3.0 * M_PI / 180);
  EXPECT_GT(std::abs(bias), 0.25 * M_PI / 180);  // constant yaw-rate bias ~0.5 deg/s
  EXPECT_LT(std::abs(bias), 0.6 * M_PI / 180);
  EXPECT_NEAR(std::sqrt(white / n), 1.0 * M_PI / 180, 0.15 * M_PI / 180);
  // The boat keeps about 10 m from the shore, starboard to it.
  for (size_t i = 0; i < states.size(); i += 50) {
    const double d = -world.LandDistance(states[i].x, states[i].y);
    EXPECT_GT(d, 7.0);
    EXPECT_LT(d, 13.0);
  }
}

TEST(Simulator, OptionsAreChecked) {
  SimulateOptions o;
  o.preset = "huge";
  EXPECT_THROW(o.ApplyPreset(), Error);
  o = SimulateOptions();
  o.ApplyPreset();
  o.fps = 3.0;  // 10 / 3 is not a whole number of images
  EXPECT_THROW(o.Check(), Error);
  o.fps = 1.0;
  o.dates = {{2014, 7, 7}, {2014, 6, 16}};
  EXPECT_THROW(o.Check(), Error);
}

}  // namespace
}  // namespace rivage::sim
