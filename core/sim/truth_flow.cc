#include "core/sim/truth_flow.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "core/sim/renderer.h"
#include "core/sim/simulator.h"
#include "core/survey/symphony_importer.h"
#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::sim {

cv::Mat TrueCorrespondence(const World& world, const CameraModel& camera, const Appearance& app_a,
                           const Rigid3d& world_from_a, const Appearance& app_b,
                           const Rigid3d& world_from_b, int threads) {
  const CameraRays rays(camera);
  const cv::Mat depth_a = RenderDepth(world, app_a, rays, world_from_a, threads);
  cv::Mat flow(camera.height, camera.width, CV_32FC2);
  const Rigid3d b_from_world = world_from_b.Inverse();
  const Eigen::Vector3d origin_b = world_from_b.translation;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto row = [&](int y) {
    cv::Vec2f* out = flow.ptr<cv::Vec2f>(y);
    const float* za = depth_a.ptr<float>(y);
    for (int x = 0; x < camera.width; ++x) {
      out[x] = cv::Vec2f(nan, nan);
      if (za[x] <= 0) continue;
      const Eigen::Vector3d point = world_from_a * (rays.At(x, y) * static_cast<double>(za[x]));
      Eigen::Vector2d pixel;
      if (!camera.Project(b_from_world * point, &pixel) || !camera.InImage(pixel)) continue;
      if (point.z() < app_b.water_level_z) continue;  // under B's water
      const Eigen::Vector3d to_point = point - origin_b;
      const double distance = to_point.norm();
      const Eigen::Vector3d dir = to_point / distance;
      const double tolerance = 0.01 * distance + 0.05;
      if (dir.z() < -1e-9 && (app_b.water_level_z - origin_b.z()) / dir.z() < distance - tolerance)
        continue;
      Hit hit;
      if (!world.Intersect(origin_b, dir, 1e-3, distance + tolerance, app_b, &hit)) continue;
      if (std::abs(hit.t - distance) > tolerance) continue;
      out[x] = cv::Vec2f(static_cast<float>(pixel.x() - x), static_cast<float>(pixel.y() - y));
    }
  };
  threads = std::max(1, threads);
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k)
    pool.emplace_back([&, k]() {
      for (int y = k; y < camera.height; y += threads) row(y);
    });
  for (std::thread& t : pool) t.join();
  return flow;
}

SimulatedSurvey LoadSimulatedSurvey(const std::string& survey_dir) {
  SimulatedSurvey s;
  s.dir = survey_dir;
  if (!HasSurveyTruth(survey_dir))
    throw Error(survey_dir + ": not a simulated survey (no truth/poses.csv)");
  s.truth = LoadSurveyTruth(survey_dir);
  SymphonyImportOptions import_options;
  import_options.check_images = false;
  ImportReport report;
  const Survey survey = ImportSymphonySurvey(survey_dir, import_options, &report);
  s.camera = survey.camera;
  const auto date = DateFromSurveyId(survey.id);
  Date d;
  const std::string& iso = s.truth.date;
  if (iso.size() == 10 && iso[4] == '-' && iso[7] == '-') {
    const auto y = ParseInteger(iso.substr(0, 4)), m = ParseInteger(iso.substr(5, 2)),
               dd = ParseInteger(iso.substr(8, 2));
    if (y && m && dd) d = Date{static_cast<int>(*y), static_cast<int>(*m), static_cast<int>(*dd)};
  }
  if (d.year == 0) {
    if (!date) throw Error(survey_dir + "/truth/scene.txt: no valid date (YYYY-MM-DD)");
    d = *date;
  }
  s.appearance =
      MakeAppearance(s.truth.seed, d.DaysSinceEpoch(), s.truth.start_hour, s.truth.overcast);
  s.appearance.water_level_z = s.truth.water_level_z;
  s.world_options.seed = s.truth.seed;
  for (const TruthChange& c : s.truth.changes) {
    if (c.id < 1 || c.id > World::kNumChanges + World::kMaxExtraChanges) continue;
    s.world_options.extra_changes =
        std::max(s.world_options.extra_changes, c.id - World::kNumChanges);
    if (static_cast<int>(s.world_options.change_days.size()) < c.id)
      s.world_options.change_days.resize(c.id, LONG_MAX);
    s.world_options.change_days[c.id - 1] = c.day < 0 ? LONG_MAX : c.day;
  }
  return s;
}

cv::Mat TrueFlowBetweenSurveys(const std::string& survey_a, seq_t seq_a,
                               const std::string& survey_b, seq_t seq_b, int threads) {
  const SimulatedSurvey a = LoadSimulatedSurvey(survey_a);
  const SimulatedSurvey b = LoadSimulatedSurvey(survey_b);
  if (a.truth.seed != b.truth.seed)
    throw Error(StringPrintf("%s and %s were simulated from different worlds (seeds %llu and %llu)",
                             survey_a.c_str(), survey_b.c_str(),
                             static_cast<unsigned long long>(a.truth.seed),
                             static_cast<unsigned long long>(b.truth.seed)));
  if (a.camera.width != b.camera.width || a.camera.height != b.camera.height)
    throw Error(survey_a + " and " + survey_b + " have different image sizes");
  if (a.world_options.change_days != b.world_options.change_days)
    throw Error(survey_a + " and " + survey_b +
                ": truth/changes.csv disagree (not simulated together)");
  const int ia = a.truth.FindSeq(seq_a), ib = b.truth.FindSeq(seq_b);
  if (ia < 0)
    throw Error(StringPrintf("%s: no frame with seq %lld", survey_a.c_str(),
                             static_cast<long long>(seq_a)));
  if (ib < 0)
    throw Error(StringPrintf("%s: no frame with seq %lld", survey_b.c_str(),
                             static_cast<long long>(seq_b)));
  const World world(a.world_options);
  return TrueCorrespondence(world, a.camera, a.appearance, a.truth.poses[ia].world_from_camera,
                            b.appearance, b.truth.poses[ib].world_from_camera, threads);
}

}  // namespace rivage::sim
