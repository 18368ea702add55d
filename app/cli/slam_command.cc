#include <sys/resource.h>

#include <cstdio>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress_bar.h"
#include "core/sim/truth_io.h"
#include "core/slam/slam_io.h"
#include "core/slam/survey_slam.h"
#include "core/survey/survey_loader.h"
#include "core/util/atomic_output.h"
#include "core/util/file.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage::cli {
namespace {

long PeakRssKb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // kilobytes on Linux
}

}  // namespace

int RunSlam(int argc, char** argv) {
  ArgParser args(
      "slam SURVEY_DIR --out DIR",
      "Visual SLAM over one survey (paper §5.1-5.2): tracks Harris corners with KLT, optimises the "
      "factor graph of GPS, compass, IMU, constant speed, motion model and reprojections, and "
      "writes "
      "poses.csv, landmarks.csv, tracks.csv, reprojection.csv and report.json.");
  args.AddPositional("SURVEY_DIR",
                     "a Symphony Lake survey folder (YYMMDD) or a generic survey folder");
  args.AddOption("out", "DIR",
                 "output folder: created whole at the end, or replaced whole if an earlier slam "
                 "made it");
  args.AddFlag("force", "replace DIR even if it holds other files (they are deleted)");
  args.AddOption("step", "N", "use every N-th row (0: automatic, >= 0.5 s between used frames)",
                 "0");
  args.AddOption("threads", "N", "solver threads", "2");
  args.AddOption("window", "N", "frames per optimisation window on long surveys", "300");
  args.AddFlag("no-turn-gain", "do not model the compass's deviation in turns (for comparison)");
  args.AddFlag("reuse-tracks", "read DIR/tracks.csv from an earlier run instead of tracking again");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  if (!args.Has("out") || args.Get("out").empty()) {
    std::fprintf(stderr, "rivage-cli slam: --out DIR is required\n%s", args.Usage().c_str());
    return kExitUsage;
  }
  const Timer timer;
  const std::string survey_dir = args.positional()[0];
  const std::string out_dir = args.Get("out");

  slam::SlamOptions options;
  options.frame_step = args.GetInt("step", 0, 1000000);
  options.num_threads = args.GetInt("threads", 1, 1024);
  options.window_frames = args.GetInt("window", 10, 1000000);
  options.estimate_compass_turn_gain = !args.Flag("no-turn-gain");
  options.window_overlap = std::min(options.window_overlap, options.window_frames / 4);
  CheckOptions(options);

  ImportReport import;
  const Survey survey = LoadSurvey(survey_dir, &import);
  const slam::FrameSelection selection = slam::SelectSlamFrames(survey, options);
  ProgressBar bar("slam " + survey.id);
  Feedback feedback(
      [&bar](double fraction, const std::string& message) { bar.Update(fraction, message); });
  const InterruptGuard interrupt(&feedback);  // before the outputs, so a signal cleans them up
  // Written into a staging folder that replaces DIR whole at the end (--reuse-tracks reads
  // the tracks of the DIR there was).
  OutputFolder out(out_dir, "slam", args.Flag("force"));

  slam::SlamReportContext context;
  context.survey_dir = survey_dir;
  context.rows = static_cast<int>(survey.frames.size());
  context.step = selection.step;
  context.segments = selection.segments;
  context.skipped_rows = selection.skipped;

  std::vector<slam::FeatureTrack> tracks;
  const std::string tracks_path = JoinPath(out_dir, slam::kSlamTracksFile);
  std::vector<std::string> unreadable;
  if (args.Flag("reuse-tracks") && FileExists(tracks_path)) {
    const std::string text = ReadTextFile(tracks_path);
    tracks = slam::ParseTracksCsv(text, tracks_path, selection.frames);
    out.WriteFile(slam::kSlamTracksFile, text);
    context.tracks_reused = true;
  } else {
    slam::TrackingStats stats;
    Feedback front_end = feedback.Sub(0.0, 0.5);
    tracks =
        slam::TrackSurveyFeatures(survey, selection.frames, options.tracker, &front_end, &stats);
    context.images_tracked = stats.images_tracked;
    context.images_unreadable = stats.images_unreadable;
    context.tracking_s = stats.tracking_s;
    unreadable = stats.unreadable_messages;
    out.WriteFile(slam::kSlamTracksFile, slam::FormatTracksCsv(selection.frames, tracks));
  }

  // The back end reports into the second half of the bar.
  Feedback back_end = feedback.Sub(0.5, 1.0);  // cancelled with `feedback`
  const slam::SlamResult result =
      slam::OptimiseSlam(survey.camera, selection.frames, std::move(tracks), options, &back_end);
  bar.Finish();

  slam::TruthMetrics truth_metrics;
  if (HasSurveyTruth(survey_dir)) {
    const SurveyTruth truth = LoadSurveyTruth(survey_dir);
    std::vector<slam::TruthBoatPose> poses;
    poses.reserve(truth.poses.size());
    for (const TruthPose& p : truth.poses) poses.push_back({p.seq, p.boat_x, p.boat_y, p.boat_yaw});
    truth_metrics = slam::EvaluateAgainstTruth(result, poses);
    context.truth = &truth_metrics;
  }
  context.time_s = timer.ElapsedSeconds();
  context.peak_rss_kb = PeakRssKb();

  out.WriteFile(slam::kSlamPosesFile, slam::FormatPosesCsv(result));
  out.WriteFile(slam::kSlamLandmarksFile, slam::FormatLandmarksCsv(result));
  out.WriteFile(slam::kSlamReprojectionFile, slam::FormatReprojectionCsv(result));
  out.WriteFile(slam::kSlamReportFile, slam::FormatSlamReport(result, context));
  feedback.ThrowIfCancelled();
  back_end.ThrowIfCancelled();
  out.Commit();

  std::printf("survey %s: %zu of %zu rows used (step %d, %d segment(s)), %d images tracked\n",
              survey.id.c_str(), result.graph.frames.size(), survey.frames.size(), selection.step,
              selection.segments, context.images_tracked);
  for (const auto& [reason, count] : selection.skipped)
    std::printf("  skipped %-20s %d rows\n", reason.c_str(), count);
  if (context.images_unreadable)
    std::printf("  skipped unreadable images %d\n", context.images_unreadable);
  std::printf("  landmarks %d of %zu tracks (", result.landmarks_valid, result.graph.tracks.size());
  bool first = true;
  for (const auto& [reason, count] : result.landmarks_dropped) {
    std::printf("%s%s %d", first ? "dropped: " : ", ", reason.c_str(), count);
    first = false;
  }
  std::printf(
      ")\n  reprojection error %.2f px before, %.2f px after, over %d observations (%d outliers "
      "dropped)\n",
      result.reproj_before_px, result.reproj_after_px, result.observations,
      result.outlier_observations);
  if (context.truth) {
    std::printf(
        "  against truth: position RMSE %.3f m (GPS %.3f m), heading RMSE %.3f deg (compass %.3f "
        "deg)\n",
        truth_metrics.position_rmse_m, truth_metrics.gps_rmse_m, truth_metrics.heading_rmse_deg,
        truth_metrics.compass_rmse_deg);
  }
  std::printf("  %.1f s, peak memory %.0f MB; wrote %s\n", context.time_s,
              context.peak_rss_kb / 1024.0, out_dir.c_str());
  for (const Diagnostic& d : import.diagnostics.errors())
    std::fprintf(stderr, "%s\n", d.ToString().c_str());
  // Skipped images and an empty result are input problems (exit 1), named, not a success.
  for (const std::string& message : unreadable)
    std::fprintf(stderr, "warning: skipped unreadable image: %s\n", message.c_str());
  const bool used_nothing = result.graph.frames.empty() || result.landmarks_valid == 0;
  if (used_nothing)
    std::fprintf(stderr, "warning: slam used no %s of %s\n",
                 result.graph.frames.empty() ? "frame" : "landmark", survey_dir.c_str());
  return import.diagnostics.HasErrors() || !unreadable.empty() || used_nothing ? kExitInputProblems
                                                                               : kExitOk;
}

}  // namespace rivage::cli
