#include <cstdio>
#include <memory>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress_bar.h"
#include "core/align/alignment.h"
#include "core/cover/view_set.h"
#include "core/cover/view_set_io.h"
#include "core/slam/slam_result_reader.h"
#include "core/survey/survey_loader.h"
#include "core/util/atomic_output.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace rivage::cli {
namespace {

// The survey's SLAM map when `<survey>/slam/` holds one and SLAM is wanted.
std::unique_ptr<slam::SlamMap> SlamOf(const std::string& survey_dir, bool wanted) {
  const std::string dir = slam::SlamDirOf(survey_dir);
  if (!wanted || !slam::HasSlamMap(dir)) return nullptr;
  return std::make_unique<slam::SlamMap>(slam::ReadSlamMap(dir));
}

}  // namespace

int RunViewSet(int argc, char** argv) {
  ArgParser args("viewset A B --alignment DIR --out DIR2",
                 "Selects the minimum view set (paper §6.1): the few aligned pairs of surveys A "
                 "and B whose views cover the shore both surveys see. Uses <survey>/slam/ when "
                 "present. Writes DIR2/viewset.csv (a_seq,b_seq), DIR2/report.json and "
                 "DIR2/shore.csv, all or nothing.");
  args.AddPositional("A", "the reference survey folder");
  args.AddPositional("B", "the other survey folder");
  args.AddOption("alignment", "DIR",
                 "folder holding alignment.csv (rivage-cli align), or the file");
  args.AddOption("out", "DIR2",
                 "output folder: created whole at the end, or replaced whole if an earlier "
                 "viewset made it");
  args.AddFlag("force", "replace DIR2 even if it holds other files (they are deleted)");
  const cover::ViewSetOptions defaults;
  const auto num = [](double v) { return StringPrintf("%g", v); };
  args.AddOption("distance", "M", "d: the boat's distance to the shore, metres",
                 num(defaults.shore_distance_m));
  args.AddOption("thickness", "M", "epsilon: the arc spans d +- epsilon, metres",
                 num(defaults.shore_thickness_m));
  args.AddOption("cell", "M", "shore raster cell size, metres", num(defaults.cell_size_m));
  args.AddOption("max-yaw-rate", "RAD_S", "reject frames turning faster (motion blur)",
                 num(defaults.max_yaw_rate));
  args.AddOption("max-position-distance", "M",
                 "similar view: camera positions at most this far apart",
                 num(defaults.max_position_distance_m));
  args.AddOption("max-axis-distance", "M",
                 "similar view: optical axes meeting the shore at most this far apart",
                 num(defaults.max_axis_distance_m));
  args.AddFlag("no-slam", "ignore <survey>/slam/: the shore line and the poses from the survey");
  args.AddFlag("json", "print report.json on stdout");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  if (!args.Has("alignment") || !args.Has("out")) {
    std::fprintf(stderr, "rivage-cli viewset: --alignment DIR and --out DIR2 are required\n\n%s",
                 args.Usage().c_str());
    return kExitUsage;
  }
  cover::ViewSetOptions options;
  options.shore_distance_m = args.GetDouble("distance");
  options.shore_thickness_m = args.GetDouble("thickness");
  options.cell_size_m = args.GetDouble("cell");
  options.max_yaw_rate = args.GetDouble("max-yaw-rate");
  options.max_position_distance_m = args.GetDouble("max-position-distance");
  options.max_axis_distance_m = args.GetDouble("max-axis-distance");
  CheckOptions(options);  // values from the command line: a refusal is a usage error

  const std::string a_dir = args.positional()[0], b_dir = args.positional()[1];
  ImportReport report_a, report_b;
  const Survey a = LoadSurvey(a_dir, &report_a);
  const Survey b = LoadSurvey(b_dir, &report_b);
  const bool slam = !args.Flag("no-slam");
  const std::unique_ptr<slam::SlamMap> slam_a = SlamOf(a_dir, slam);
  const std::unique_ptr<slam::SlamMap> slam_b = SlamOf(b_dir, slam);
  std::string alignment_path = args.Get("alignment");
  if (IsDirectory(alignment_path)) alignment_path = JoinPath(alignment_path, "alignment.csv");
  const align::Alignment alignment = align::ReadAlignmentCsv(alignment_path);

  ProgressBar bar("viewset");
  Feedback feedback([&bar](double f, const std::string& m) { bar.Update(f, m); });
  const InterruptGuard interrupt(&feedback);  // Ctrl-C: exit 4, the staging folder removed
  OutputFolder out(args.Get("out"), "viewset", args.Flag("force"));
  const cover::ViewSet vs =
      cover::SelectViewSet(a, slam_a.get(), b, slam_b.get(), alignment, options, &feedback);
  bar.Finish();
  const std::string json = cover::ViewSetReportJson(vs, options, a.id, b.id);
  cover::WriteViewSetCsv(out.File("viewset.csv"), vs);
  cover::WriteShoreCellsCsv(out.File("shore.csv"), vs);
  out.WriteFile("report.json", json);
  feedback.ThrowIfCancelled();
  out.Commit();

  if (args.Flag("json")) std::fputs(json.c_str(), stdout);
  std::fprintf(stderr,
               "viewset %s / %s: %zu of %d pairs selected, coverage %.1f %% of the co-visible "
               "shore (%d of %d cells; shore from %s / %s), %d rejected, %.3f s; wrote %s\n",
               a.id.c_str(), b.id.c_str(), vs.pairs.size(), vs.candidates, 100 * vs.coverage,
               vs.covered_cells, vs.covisible_cells, vs.shore_source_a.c_str(),
               vs.shore_source_b.c_str(), vs.rejected.Total(), vs.time_s, args.Get("out").c_str());
  if (vs.rejected.unknown_frame > 0) {
    std::fprintf(stderr, "rivage-cli viewset: %d pairs of %s name frames not in the surveys\n",
                 vs.rejected.unknown_frame, alignment_path.c_str());
    return kExitInputProblems;
  }
  return kExitOk;
}

}  // namespace rivage::cli
