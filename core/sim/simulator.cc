#include "core/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/geometry/symphony_pose.h"
#include "core/sim/random.h"
#include "core/sim/season.h"
#include "core/sim/truth_io.h"
#include "core/sim/world.h"
#include "core/survey/symphony_importer.h"
#include "core/util/atomic_output.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/image_io.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage::sim {
namespace {

// Values as image_auxilliary.csv stores them (6 decimals): the simulator renders with what
// the importer will read back, so the importer's pose of the true values is the truth.
double Round6(double v) { return std::round(v * 1e6) / 1e6; }

CameraModel RoundedCamera(const CameraModel& c) {
  CameraModel out = c;
  out.fx = Round6(c.fx);
  out.fy = Round6(c.fy);
  out.cx = Round6(c.cx);
  out.cy = Round6(c.cy);
  return out;
}

std::vector<RouteLeg> MakeRoute(const World& world, const SimulateOptions& options,
                                uint64_t survey_seed) {
  Rng rng(HashCombine(survey_seed, 0x4007E));
  std::vector<RouteLeg> legs;
  if (options.preset == "tiny") {
    // Start and stop a few metres apart from one survey to the next.
    const double s0 = world.tiny_start() + rng.Uniform(-3.0, 3.0);
    legs.push_back({&world.main_loop(), s0, s0 + options.tiny_length + rng.Uniform(-2.0, 2.0)});
    return legs;
  }
  const Loop& main = world.main_loop();
  const double s0 = rng.Uniform(0.0, 40.0);
  legs.push_back({&main, s0, s0 + main.length - rng.Uniform(10.0, 40.0)});
  const Loop& island = world.island_loop();
  // Join the island where it is nearest to the end of the main leg.
  const Eigen::Vector2d end = main.At(legs[0].s_end);
  double best = 1e18, s_island = 0.0;
  for (double s = 0; s < island.length; s += 1.0) {
    const double d = (island.At(s) - end).squaredNorm();
    if (d < best) {
      best = d;
      s_island = s;
    }
  }
  legs.push_back({&island, s_island, s_island + island.length - rng.Uniform(5.0, 25.0)});
  return legs;
}

}  // namespace

void SimulateOptions::ApplyPreset() {
  if (preset == "tiny") {
    if (dates.empty()) dates = {{2014, 6, 16}, {2014, 7, 7}};
    if (fps == 0) fps = 1.0;
    // Half size keeps two surveys well under a minute on two shared cores (--size full
    // gives 704 x 480 at about four times the cost).
    if (scale == 0) scale = 0.5;
  } else if (preset == "demo") {
    if (dates.empty())
      dates = {{2014, 1, 6},  {2014, 3, 14}, {2014, 5, 2},
               {2014, 7, 15}, {2014, 9, 23}, {2014, 11, 5}};
    if (fps == 0) fps = 1.0 / 3.0;
    if (scale == 0) scale = 0.5;
    if (trajectory.manoeuvres == 0) trajectory.manoeuvres = 1;
  } else {
    throw Error("unknown simulator preset '" + preset + "' (expected tiny or demo)");
  }
}

void SimulateOptions::Check() const {
  RIVAGE_CHECK(preset == "tiny" || preset == "demo", "SimulateOptions.preset must be tiny or demo");
  RIVAGE_CHECK(!dates.empty(), "SimulateOptions.dates: no survey dates");
  // The lower bound keeps 10 / fps a sane image step (1e-18 once overflowed lround).
  RIVAGE_CHECK(fps >= kMinFps && fps <= 10,
               StringPrintf("SimulateOptions.fps must be in [%g, 10]", kMinFps));
  const double step = 10.0 / fps;
  RIVAGE_CHECK(
      std::abs(step - std::round(step)) < 1e-6,
      StringPrintf("SimulateOptions.fps: 10 / %g is not a whole number of 10 Hz images", fps));
  RIVAGE_CHECK(scale > 0.1 && scale <= 1.0, "SimulateOptions.scale must be in (0.1, 1]");
  RIVAGE_CHECK(jpeg_quality >= 50 && jpeg_quality <= 100,
               "SimulateOptions.jpeg_quality must be in [50, 100]");
  RIVAGE_CHECK(tiny_length >= 20 && tiny_length <= 400,
               "SimulateOptions.tiny_length must be in [20, 400] m");
  RIVAGE_CHECK(truth_point_step >= 4, "SimulateOptions.truth_point_step must be >= 4");
  RIVAGE_CHECK(extra_changes >= 0 && extra_changes <= World::kMaxExtraChanges,
               "SimulateOptions.extra_changes must be in [0, 100]");
  for (size_t i = 1; i < dates.size(); ++i)
    RIVAGE_CHECK(dates[i].DaysSinceEpoch() > dates[i - 1].DaysSinceEpoch(),
                 "SimulateOptions.dates must be distinct and in order: " + dates[i].ToIso());
  render.Check();
  trajectory.Check();
  noise.Check();
}

void SurveyWeather(uint64_t seed, long day, double* start_hour, double* overcast) {
  Rng rng(HashCombine(HashCombine(seed, 0xDA7E), static_cast<uint64_t>(day)));
  *start_hour = rng.Uniform(9.5, 15.0);
  *overcast = rng.Chance(0.35) ? rng.Uniform(0.6, 1.0) : rng.Uniform(0.0, 0.25);
}

std::vector<long> ChangeDays(const std::vector<Date>& dates, int count) {
  std::vector<long> days;
  if (dates.size() < 2) return days;
  for (int k = 0; k < count; ++k) {
    const size_t i = k % (dates.size() - 1);
    days.push_back((dates[i].DaysSinceEpoch() + dates[i + 1].DaysSinceEpoch()) / 2);
  }
  return days;
}

SimulateResult Simulate(const std::string& out_dir, SimulateOptions options, Feedback* feedback) {
  options.ApplyPreset();
  options.Check();
  Timer timer;
  Feedback build(feedback, 0.0, 0.02);
  build.SetProgress(0.0, "building the lake");
  WorldOptions world_options;
  world_options.seed = options.seed;
  world_options.extra_changes = options.extra_changes;
  world_options.change_days = ChangeDays(options.dates, World::kNumChanges + options.extra_changes);
  const World world(world_options);

  const CameraModel camera = RoundedCamera(options.camera.Scaled(options.scale));
  const CameraRays rays(camera);
  const int image_step = static_cast<int>(std::lround(10.0 / options.fps));

  // Plan every survey first, so that progress is by frames over the whole job.
  struct Plan {
    Date date;
    long day;
    double hour, overcast;
    uint64_t seed;
    std::vector<BoatState> states;
    std::vector<Measurement> readings;
  };
  std::vector<Plan> plans;
  size_t total_frames = 0;
  for (const Date& date : options.dates) {
    Plan plan;
    plan.date = date;
    plan.day = date.DaysSinceEpoch();
    SurveyWeather(options.seed, plan.day, &plan.hour, &plan.overcast);
    plan.seed = HashCombine(options.seed, static_cast<uint64_t>(plan.day));
    plan.states = SimulateBoat(MakeRoute(world, options, plan.seed), options.trajectory, plan.seed);
    plan.readings = SimulateSensors(plan.states, options.noise, plan.seed);
    total_frames += (plan.states.size() + image_step - 1) / image_step;
    plans.push_back(std::move(plan));
  }

  // Each survey is written into a staging folder and all are moved into place at the end, so
  // a failure or a cancellation leaves nothing, and a folder that holds data simulate did not
  // write (a real survey) is refused before any rendering. Sensors only rewrites one file of
  // each (atomically) in place.
  std::vector<std::unique_ptr<OutputFolder>> outputs;
  struct AbortInReverse {  // the last folder first, so parents they created empty out in turn
    std::vector<std::unique_ptr<OutputFolder>>* outputs;
    ~AbortInReverse() {
      while (!outputs->empty()) outputs->pop_back();
    }
  } abort_in_reverse{&outputs};
  auto survey_id = [](const Date& d) {
    return StringPrintf("%02d%02d%02d", d.year % 100, d.month, d.day);
  };
  if (!options.sensors_only) {
    for (const Plan& plan : plans) {
      const std::string dir = JoinPath(out_dir, survey_id(plan.date));
      // A survey simulated before (it has truth) is replaced, as is anything with --force.
      outputs.push_back(
          std::make_unique<OutputFolder>(dir, "simulate", options.force || HasSurveyTruth(dir)));
    }
  }
  SimulateResult result;
  size_t done = 0;
  Feedback render(feedback, 0.02, 1.0);
  for (size_t plan_index = 0; plan_index < plans.size(); ++plan_index) {
    const Plan& plan = plans[plan_index];
    const std::string id = survey_id(plan.date);
    const std::string final_dir = JoinPath(out_dir, id);
    const std::string dir = options.sensors_only ? final_dir : outputs[plan_index]->staging();
    const Appearance app = MakeAppearance(options.seed, plan.day, plan.hour, plan.overcast);
    Rng rng(HashCombine(plan.seed, 0x5E9));
    const seq_t seq0 = 1000 + rng.UniformInt(0, 4000);
    // UNIX time: the survey day at its local solar hour (solar noon is ~11:35 UTC here).
    const double t0 = plan.day * 86400.0 + (plan.hour - 0.41) * 3600.0;

    Survey survey;
    survey.id = id;
    survey.camera = camera;
    survey.origin =
        GeoOrigin{kSymphonyUtmZone, true, kSymphonyOriginEasting, kSymphonyOriginNorthing};
    SurveyTruth truth;
    truth.seed = options.seed;
    truth.date = plan.date.ToIso();
    truth.start_hour = plan.hour;
    truth.overcast = plan.overcast;
    truth.water_level_z = app.water_level_z;
    truth.image_scale = options.scale;
    for (const WorldChange& c : world.changes())
      truth.changes.push_back(
          {c.id, c.kind, c.position, c.radius, c.day == LONG_MAX ? -1 : c.day, plan.day >= c.day});
    std::vector<TruthPoint> points;
    const int point_step =
        std::max(4, static_cast<int>(std::lround(options.truth_point_step * options.scale)));

    SurveyTruth old;  // sensors only: what the folder holds
    if (options.sensors_only) {
      RIVAGE_CHECK(HasSurveyTruth(dir),
                   "simulate: sensors only, but " + dir + " holds no simulated survey");
      old = LoadSurveyTruth(dir);
      size_t rows = 0;
      for (size_t i = 0; i < plan.states.size(); i += image_step) ++rows;
      RIVAGE_CHECK(old.seed == options.seed && old.date == truth.date && old.poses.size() == rows,
                   "simulate: sensors only, but " + dir + " was simulated with other arguments");
    }
    RenderedFrame frame;
    for (size_t i = 0; i < plan.states.size(); i += image_step) {
      render.ThrowIfCancelled();
      const BoatState& s = plan.states[i];
      const Measurement& m = plan.readings[i];
      Frame f;
      f.seq = seq0 + static_cast<seq_t>(i);
      f.t = Round6(t0 + s.t);
      f.x = m.x;
      f.y = m.y;
      f.theta = m.theta;
      f.pan = Round6(s.pan);
      f.tilt = Round6(s.tilt);
      f.omega = m.omega;
      f.battery = 13.2 - 0.00012 * s.t;
      f.rc = 1.0;
      survey.frames.push_back(f);

      TruthPose pose;
      pose.seq = f.seq;
      pose.t = f.t;
      pose.boat_x = Round6(s.x);
      pose.boat_y = Round6(s.y);
      pose.boat_yaw = std::round(s.yaw * 1e9) / 1e9;
      pose.pan = f.pan;
      pose.tilt = f.tilt;
      pose.world_from_camera =
          SymphonyWorldFromCamera(pose.boat_x, pose.boat_y, pose.boat_yaw, pose.pan, pose.tilt);
      truth.poses.push_back(pose);
      if (options.sensors_only) {
        ++done;
        continue;
      }

      RenderFrame(world, app, rays, pose.world_from_camera, s.t, options.render, &frame);
      const std::string path = JoinPath(dir, SymphonyImagePath(f.seq));
      CreateDirectories(path.substr(0, path.find_last_of('/')));
      WriteImage(path, frame.image, options.jpeg_quality);  // not optimised: deterministic

      for (int y = point_step / 2; y < camera.height; y += point_step)
        for (int x = point_step / 2; x < camera.width; x += point_step) {
          const float z = frame.depth.at<float>(y, x);
          if (z <= 0) continue;
          TruthPoint p;
          p.seq = f.seq;
          p.pixel = {x, y};
          p.depth = z;
          p.point_in_world = pose.world_from_camera * (rays.At(x, y) * static_cast<double>(z));
          points.push_back(p);
        }
      ++done;
      render.SetProgress(static_cast<double>(done) / total_frames,
                         StringPrintf("survey %s, frame %zu", id.c_str(), survey.frames.size()));
    }
    WriteTextFile(JoinPath(dir, "image_auxilliary.csv"), FormatSymphonyCsv(survey));
    if (options.sensors_only) {
      // The true poses do not depend on the sensors: a mismatch means other arguments.
      for (size_t k = 0; k < truth.poses.size(); ++k) {
        RIVAGE_CHECK(old.poses[k].seq == truth.poses[k].seq &&
                         std::abs(old.poses[k].boat_x - truth.poses[k].boat_x) < 1e-5 &&
                         std::abs(old.poses[k].boat_y - truth.poses[k].boat_y) < 1e-5,
                     "simulate: sensors only, but " + dir + " was simulated with other arguments");
      }
    } else {
      WriteSurveyTruth(dir, truth);
      WriteTruthPoints(dir, points);
    }
    result.survey_dirs.push_back(final_dir);
    result.frames += static_cast<int>(survey.frames.size());
  }
  render.ThrowIfCancelled();
  for (auto& output : outputs) output->Commit();
  result.seconds = timer.ElapsedSeconds();
  return result;
}

}  // namespace rivage::sim
