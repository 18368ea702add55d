// rivage-cli export: labels, changes and a report of a project, into one folder.
#include <cstdio>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "core/export/project_export.h"
#include "core/project/project.h"
#include "core/util/feedback.h"

namespace rivage::cli {

int RunExport(int argc, char** argv) {
  ArgParser args(
      "export P.rivage --out DIR",
      "Writes DIR (whole or not at all, replacing an earlier export): pairs.csv, labels.csv,\n"
      "labels.json (every label, docs/labels.md), changes.geojson (WGS84), changes_coco.json,\n"
      "coarse_truth_A_B.csv (for align-eval --truth), changes/ID/ (crops of both dates and a\n"
      "flicker GIF), map.png and report.html (one self-contained page).");
  args.AddPositional("P.rivage", "the project file");
  args.AddOption("out", "DIR", "output folder");
  args.AddFlag("force", "replace DIR even if it holds files export did not write (deleted)");
  args.AddFlag("quiet", "no progress bar");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  if (!args.Has("out")) {
    std::fprintf(stderr, "rivage-cli export: --out DIR is required\n\n%s", args.Usage().c_str());
    return kExitUsage;
  }
  project::Project project =
      project::Project::Open(args.positional()[0], project::OpenMode::kReadWriteOrReadOnly);
  const bool quiet = args.Flag("quiet");
  ProgressBar bar("export");
  Feedback feedback([&](double f, const std::string& m) {
    if (!quiet) bar.Update(f, m);
  });
  const exports::ExportSummary s =
      exports::ExportProject(project, args.Get("out"), &feedback, args.Flag("force"));
  if (!quiet) bar.Finish();
  std::fprintf(stderr,
               "export: %d comparisons, %d pairs, %d labels, %d annotations; %d files in %s\n",
               s.comparisons, s.pairs, s.labels, s.annotations, s.files, args.Get("out").c_str());
  return kExitOk;
}

}  // namespace rivage::cli
