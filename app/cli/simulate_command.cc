#include <cmath>
#include <cstdio>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress_bar.h"
#include "core/sim/simulator.h"
#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::cli {
namespace {

// "2014-01-06,2014-03-14" -> dates; throws rivage::Error naming the bad one.
std::vector<Date> ParseDates(const std::string& list) {
  std::vector<Date> dates;
  std::vector<std::string_view> fields;
  SplitFields(list, ',', &fields);
  for (std::string_view f : fields) {
    const std::string s(f);
    bool ok = s.size() == 10 && s[4] == '-' && s[7] == '-';
    Date d;
    if (ok) {
      const auto y = ParseInteger(s.substr(0, 4)), m = ParseInteger(s.substr(5, 2)),
                 day = ParseInteger(s.substr(8, 2));
      ok = y && m && day && *y >= 2000 && *y <= 2099 && *m >= 1 && *m <= 12 && *day >= 1 &&
           *day <= 31;
      if (ok) {
        d = Date{static_cast<int>(*y), static_cast<int>(*m), static_cast<int>(*day)};
        ok = DateFromSurveyId(StringPrintf("%02d%02d%02d", d.year % 100, d.month, d.day))
                 .has_value();
      }
    }
    if (!ok)
      throw UsageError("option --dates: '" + s +
                       "' is not a date YYYY-MM-DD between 2000 and 2099");
    dates.push_back(d);
  }
  return dates;
}

}  // namespace

int RunSimulate(int argc, char** argv) {
  ArgParser args("simulate --out DIR",
                 "Simulates surveys of a lakeshore across the seasons, with ground truth, in the "
                 "Symphony Lake layout.");
  args.AddOption("out", "DIR", "folder to write the surveys to (one YYMMDD folder per date)");
  args.AddOption("preset", "NAME",
                 "tiny (2 surveys, 100 m of shore, for tests) or demo (6 surveys, whole lake)",
                 "tiny");
  args.AddOption("dates", "LIST",
                 "survey dates YYYY-MM-DD, comma-separated (default: the preset's)");
  args.AddOption("seed", "N", "world seed: another seed, another lake", "1");
  args.AddOption("fps", "F", "frames per second, 10/F whole (default: tiny 1, demo 1/3)");
  args.AddOption("size", "full|half", "704x480 or 352x240 (default: half)");
  args.AddOption("extra-changes", "N",
                 "plant N more changes along the shore, one every 9 m from the tiny stretch's "
                 "start (object added, shrub gone, object removed, shrub grown, tree fallen), "
                 "to measure change candidates on",
                 "0");
  args.AddOption("threads", "N", "render threads (the output does not depend on it)", "2");
  args.AddFlag("force",
               "replace survey folders that hold data simulate did not write (deleting it)");
  args.AddFlag("sensors-only",
               "rewrite only the sensor readings (image_auxilliary.csv) of surveys simulated "
               "before with the same arguments: images and truth do not depend on them");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  if (!args.Has("out")) {
    std::fprintf(stderr, "rivage-cli simulate: --out DIR is required\n\n%s", args.Usage().c_str());
    return kExitUsage;
  }
  sim::SimulateOptions options;
  options.preset = args.Get("preset");
  if (args.Has("dates")) options.dates = ParseDates(args.Get("dates"));
  // 32 bits: what the seed always was (a larger value once wrapped silently).
  options.seed = static_cast<uint64_t>(args.GetInt64("seed", 0, 4294967295LL));
  if (args.Has("fps")) options.fps = args.GetDouble("fps", sim::kMinFps, 10.0);
  if (args.Has("size")) {
    const std::string size = args.Get("size");
    if (size == "full")
      options.scale = 1.0;
    else if (size == "half")
      options.scale = 0.5;
    else
      throw UsageError("option --size: must be full or half, not '" + size + "'");
  }
  if (options.preset != "tiny" && options.preset != "demo")
    throw UsageError("option --preset: must be tiny or demo, not '" + options.preset + "'");
  options.render.threads = args.GetInt("threads", 1, 256);
  options.extra_changes = args.GetInt("extra-changes", 0, sim::World::kMaxExtraChanges);
  options.sensors_only = args.Flag("sensors-only");
  options.force = args.Flag("force");
  options.ApplyPreset();
  if (args.Has("fps")) {
    // Accept 0.33 for one frame every 3 s: snap to the nearest 10 / n.
    const double n = std::round(10.0 / options.fps);
    if (n >= 1 && std::abs(10.0 / options.fps - n) < 0.05 * n) options.fps = 10.0 / n;
    if (std::abs(10.0 / options.fps - n) > 1e-6)
      throw UsageError("option --fps: 10 / " + args.Get("fps") +
                       " is not a whole number of the recorder's 10 Hz images (10, 5, 3.33, 2.5, "
                       "2, 1, 0.5, 0.33, ...)");
  }

  ProgressBar bar("simulate");
  Feedback feedback(
      [&](double fraction, const std::string& message) { bar.Update(fraction, message); });
  const InterruptGuard interrupt(&feedback);
  const sim::SimulateResult result = sim::Simulate(args.Get("out"), options, &feedback);
  bar.Finish();
  if (options.sensors_only) {
    std::printf("rewrote the sensor readings of %zu surveys, %d frames, in %.1f s\n",
                result.survey_dirs.size(), result.frames, result.seconds);
  } else {
    std::printf("wrote %zu surveys, %d frames in %.1f s (%.1f frames/s)\n",
                result.survey_dirs.size(), result.frames, result.seconds,
                result.frames / std::max(1e-9, result.seconds));
  }
  for (const std::string& dir : result.survey_dirs) std::printf("  %s\n", dir.c_str());
  return kExitOk;
}

}  // namespace rivage::cli
