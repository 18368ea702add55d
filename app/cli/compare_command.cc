// rivage-cli compare: the whole comparison of two surveys of a project (paper §5–6), stored in
// the project (docs/compare.md).
#include <unistd.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/align_common.h"
#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress_bar.h"
#include "core/compare/compare_surveys.h"
#include "core/engine/engine.h"
#include "core/project/project.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "core/util/json_writer.h"

namespace rivage::cli {
namespace {

void WriteSummary(JsonWriter& json, const compare::CompareSummary& s) {
  json.BeginObject()
      .Field("comparison", s.comparison)
      .Field("a", s.a)
      .Field("b", s.b)
      .Field("method", s.method)
      .Field("candidates", s.candidates)
      .Field("selected", s.selected)
      .Field("coverage", s.coverage)
      .Field("registered", s.registered)
      .Field("reused", s.reused);
  json.Key("quality")
      .BeginObject()
      .Field("precise", s.quality.precise)
      .Field("coarse", s.quality.coarse)
      .Field("misaligned", s.quality.misaligned)
      .EndObject();
  json.Key("failures").BeginArray();
  for (const std::string& f : s.failures) json.Value(f);
  json.EndArray();
  json.Field("time_s", s.time_s).EndObject();
}

}  // namespace

int RunCompare(int argc, char** argv) {
  ArgParser args(
      "compare P.rivage A B [--method M] [--jobs N] [--json]",
      "Compares survey B with survey A (ids: the YYMMDD folder names of surveys of the project):\n"
      "SLAM where missing, coarse alignment, minimum view set, then the registration of each\n"
      "selected pair (local search + SIFT Flow with the shore mask), every result stored in the\n"
      "project as it is made. Run again after an interruption, it reuses what is stored.\n"
      "--consecutive compares each survey with the next by date, --all every pair.");
  args.AddPositional("P.rivage", "the project file (rivage-cli project create)");
  args.AddPositional("A", "reference survey id", false);
  args.AddPositional("B", "survey registered onto A", false);
  args.AddOption("method", "M", "coarse alignment: slam (gps when a survey has no image), gps, ...",
                 "slam");
  args.AddOption("jobs", "N", "pairs registered at once, 0 = one per core", "0");
  args.AddFlag("consecutive", "compare every survey with the next one by date");
  args.AddFlag("all", "compare every pair of surveys");
  args.AddFlag("json", "print the summary as JSON on stdout (an array with --consecutive/--all)");
  args.AddFlag("quiet", "no progress bar");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  const std::vector<std::string>& pos = args.positional();
  const bool many = args.Flag("consecutive") || args.Flag("all");
  if (many == (pos.size() == 3) || (!many && pos.size() != 3) ||
      (args.Flag("consecutive") && args.Flag("all"))) {
    std::fprintf(stderr,
                 "rivage-cli compare: give either A and B, or --consecutive, or --all\n\n%s",
                 args.Usage().c_str());
    return kExitUsage;
  }
  compare::CompareOptions options;
  const auto method = align::ParseAlignMethod(args.Get("method"));
  if (!method) {
    std::fprintf(stderr, "rivage-cli compare: unknown --method '%s'\n", args.Get("method").c_str());
    return kExitUsage;
  }
  options.align.method = *method;
  options.align.run_slam = ChildProcessSlamRunner();
  options.jobs = args.GetInt("jobs");
  if (options.jobs < 0) throw Error("option --jobs: must be >= 0");

  project::Project project = project::Project::Open(pos[0], project::OpenMode::kReadWrite);
  std::vector<std::pair<std::string, std::string>> todo;
  if (args.Flag("consecutive")) {
    todo = compare::ConsecutiveSurveyPairs(project);
  } else if (args.Flag("all")) {
    todo = compare::AllSurveyPairs(project);
  } else {
    todo.emplace_back(pos[1], pos[2]);
  }
  engine::EngineOptions engine_options;
  engine_options.threads = options.jobs;
  engine::Engine engine(engine_options);

  // While comparing, stdout goes to stderr: the SLAM children share this process's streams,
  // and with --json only the summary may reach stdout.
  std::fflush(stdout);
  const int saved_stdout = args.Flag("json") ? dup(STDOUT_FILENO) : -1;
  if (saved_stdout >= 0) dup2(STDERR_FILENO, STDOUT_FILENO);
  const bool quiet = args.Flag("quiet");
  std::vector<compare::CompareSummary> summaries;
  bool problems = false;
  for (size_t i = 0; i < todo.size(); ++i) {
    const auto& [a, b] = todo[i];
    ProgressBar bar("compare " + a + " " + b);
    Feedback feedback([&](double f, const std::string& m) {
      if (!quiet) bar.Update(f, m);
    });
    const InterruptGuard guard([&feedback] { feedback.Cancel(); });
    summaries.push_back(compare::CompareSurveys(project, engine, a, b, options, &feedback));
    if (!quiet) bar.Finish();
    const compare::CompareSummary& s = summaries.back();
    for (const std::string& f : s.failures) std::fprintf(stderr, "warning: %s\n", f.c_str());
    problems = problems || !s.failures.empty();
    if (!args.Flag("json")) {
      std::printf(
          "comparison %lld: %s onto %s (%s), %d of %d pairs (coverage %.2f), %d registered "
          "(%d reused): %d precise, %d coarse, %d misaligned, %.1f s\n",
          static_cast<long long>(s.comparison), s.b.c_str(), s.a.c_str(), s.method.c_str(),
          s.selected, s.candidates, s.coverage, s.registered, s.reused, s.quality.precise,
          s.quality.coarse, s.quality.misaligned, s.time_s);
    }
  }
  if (args.Flag("json")) {
    std::fflush(stdout);
    dup2(saved_stdout, STDOUT_FILENO);
    close(saved_stdout);
    JsonWriter json;
    if (many) json.BeginArray();
    for (const compare::CompareSummary& s : summaries) WriteSummary(json, s);
    if (many) json.EndArray();
    std::printf("%s\n", json.str().c_str());
  }
  return problems ? kExitInputProblems : kExitOk;
}

}  // namespace rivage::cli
