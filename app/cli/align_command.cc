// rivage-cli align: coarse alignment of two surveys (paper §5).
#include <cstdio>

#include "app/cli/align_common.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress_bar.h"
#include "core/survey/survey_loader.h"
#include "core/util/text.h"

namespace rivage::cli {

int RunAlign(int argc, char** argv) {
  ArgParser args(
      "align SURVEY_A SURVEY_B --method M --out DIR",
      "Coarse alignment (paper §5): for each frame of A (one every --step-s seconds), the frame "
      "of B that shows the same place. Pose methods: gps (raw GPS and compass), slam (SLAM "
      "positions and observed shore points; runs SLAM first when SURVEY/slam/ is missing). "
      "Appearance methods, in a cost matrix over the pairs within --window-m and --window-deg "
      "and the best monotone path through it: orb (cross-checked ORB matches), siftflow (SIFT "
      "Flow energy at 44x30), seqslam (patch-normalised thumbnails, OpenSeqSLAM), cnn (a layer "
      "of --model). Writes alignment.csv, matrix.png, matrix.csv, path.csv and report.json.");
  args.AddPositional("SURVEY_A", "the reference survey (YYMMDD folder or generic survey)");
  args.AddPositional("SURVEY_B", "the survey aligned onto it");
  args.AddOption("method", "M", "gps, slam, orb, siftflow, seqslam or cnn", "slam");
  args.AddOption("out", "DIR", "output folder (created whole)");
  AddAlignOptions(&args);
  args.AddFlag("quiet", "no progress bar");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  if (!args.Has("out") || args.Get("out").empty()) {
    std::fprintf(stderr, "rivage-cli align: --out DIR is required\n%s", args.Usage().c_str());
    return kExitUsage;
  }
  const auto method = align::ParseAlignMethod(args.Get("method"));
  if (!method) {
    std::fprintf(stderr,
                 "rivage-cli align: unknown --method '%s' (gps, slam, orb, siftflow, "
                 "seqslam, cnn)\n",
                 args.Get("method").c_str());
    return kExitUsage;
  }
  align::AlignOptions options = AlignOptionsFrom(args);
  options.method = *method;
  options.Check();
  const std::string a_dir = args.positional()[0], b_dir = args.positional()[1];
  ImportReport import_a, import_b;
  const Survey a = LoadSurvey(a_dir, &import_a);
  const Survey b = LoadSurvey(b_dir, &import_b);

  ProgressBar bar(std::string("align ") + align::AlignMethodName(*method));
  const bool quiet = args.Flag("quiet");
  Feedback feedback([&](double f, const std::string& m) {
    if (!quiet) bar.Update(f, m);
  });
  InterruptGuard interrupt([&feedback] { feedback.Cancel(); });
  align::AlignResult result;
  try {
    result = align::AlignSurveysDetailed(a, b, options, &feedback);
  } catch (const align::NoOverlap& e) {
    if (!quiet) bar.Finish();
    std::fprintf(stderr, "rivage-cli align: %s; nothing written\n", e.what());
    return kExitInputProblems;
  }
  if (!quiet) bar.Finish();
  WriteAlignOutputs(args.Get("out"), result, options, a_dir, b_dir);

  const align::AlignStats& s = result.stats;
  std::printf(
      "%s: %zu of %d frames of %s matched in %s (%d frames); %lld of %lld pairs scored "
      "(%.1f %% skipped by the window), %.2f s; wrote %s\n",
      result.alignment.method.c_str(), result.alignment.matches.size(), s.frames_a, a.id.c_str(),
      b.id.c_str(), s.frames_b, static_cast<long long>(s.pairs_scored),
      static_cast<long long>(s.pairs_total),
      s.pairs_total ? 100.0 * (1.0 - double(s.pairs_scored) / s.pairs_total) : 0.0, s.time_s,
      args.Get("out").c_str());
  const int missing = s.images_missing_a + s.images_missing_b;
  if (missing) {
    std::fprintf(stderr,
                 "rivage-cli align: %d sampled frame(s) skipped: image missing or "
                 "unreadable (%d of %s, %d of %s)\n",
                 missing, s.images_missing_a, a.id.c_str(), s.images_missing_b, b.id.c_str());
  }
  for (const ImportReport* r : {&import_a, &import_b})
    for (const Diagnostic& d : r->diagnostics.errors())
      std::fprintf(stderr, "%s\n", d.ToString().c_str());
  const bool rejected =
      missing > 0 || import_a.diagnostics.HasErrors() || import_b.diagnostics.HasErrors();
  return rejected ? kExitInputProblems : kExitOk;
}

}  // namespace rivage::cli
