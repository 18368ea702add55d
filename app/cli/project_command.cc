// rivage-cli project create|info: the project file (core/project) from the command line.
#include <cstdio>
#include <cstring>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress_bar.h"
#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "core/project/survey_import.h"
#include "core/util/feedback.h"
#include "core/util/json_writer.h"

namespace rivage::cli {
namespace {

using project::OpenMode;
using project::Project;

void WriteQuality(JsonWriter& json, const project::QualityCounts& q) {
  json.Key("quality")
      .BeginObject()
      .Field("precise", q.precise)
      .Field("coarse", q.coarse)
      .Field("misaligned", q.misaligned)
      .EndObject();
}

int RunProjectCreate(int argc, char** argv) {
  ArgParser args("project create P.rivage SURVEY_OR_DIR",
                 "Creates a project file (or adds to an existing one) with the surveys given: "
                 "each argument is a survey folder or a folder of survey folders (YYMMDD). "
                 "The surveys' data stay where they are; the project records where they live "
                 "and what their import found. Exit 1 when a survey or some rows could not be "
                 "read (each one is named on stderr).");
  args.AddPositional("P.rivage", "the project file");
  args.AddPositional("SURVEY_OR_DIR", "survey folders, or folders of survey folders", true, true);
  args.AddFlag("json",
               "print {\"project\", \"imported\": [ids], \"failures\", \"problems\", "
               "\"rejected_rows\"}");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  const std::string path = args.positional()[0];
  const std::vector<std::string> inputs(args.positional().begin() + 1, args.positional().end());

  Project project = Project::OpenOrCreate(path);
  ProgressBar bar("importing");
  Feedback feedback([&bar](double f, const std::string& m) { bar.Update(f, m); });
  InterruptGuard interrupt([&feedback] { feedback.Cancel(); });
  const project::ImportOutcome outcome = project::ImportSurveys(&project, inputs, &feedback);
  bar.Finish();

  for (const std::string& failure : outcome.failures)
    std::fprintf(stderr, "rivage-cli project create: not imported: %s\n", failure.c_str());
  for (const std::string& problem : outcome.problems)
    std::fprintf(stderr, "rivage-cli project create: imported with errors: %s\n", problem.c_str());
  if (args.Flag("json")) {
    JsonWriter json;
    json.BeginObject().Field("project", path).Key("imported").BeginArray();
    for (const std::string& id : outcome.imported) json.Value(id);
    json.EndArray().Key("failures").BeginArray();
    for (const std::string& failure : outcome.failures) json.Value(failure);
    json.EndArray().Key("problems").BeginArray();
    for (const std::string& problem : outcome.problems) json.Value(problem);
    json.EndArray().Field("rejected_rows", outcome.rejected_rows).EndObject();
    std::printf("%s\n", json.str().c_str());
  } else {
    for (const std::string& id : outcome.imported) {
      const auto s = project.FindSurvey(id);
      std::printf("%s  %6d frames  %6d images  %s\n", id.c_str(), s->frames, s->images_found,
                  s->root.c_str());
    }
    std::printf("%s: %zu survey(s) imported, %zu not, %d row(s) rejected\n", path.c_str(),
                outcome.imported.size(), outcome.failures.size(), outcome.rejected_rows);
  }
  if (outcome.imported.empty()) return kExitFailure;
  const bool clean = outcome.failures.empty() && outcome.problems.empty();
  return clean && outcome.rejected_rows == 0 ? kExitOk : kExitInputProblems;
}

int RunProjectInfo(int argc, char** argv) {
  ArgParser args("project info P.rivage",
                 "Summarises a project: schema version, surveys, comparisons, pairs and their "
                 "quality. Opens the file read-only: it never waits for a process writing it "
                 "and never changes it.");
  args.AddPositional("P.rivage", "the project file");
  args.AddFlag("json", "print one JSON object (docs/project-file.md)");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  const std::string path = args.positional()[0];
  Project project = Project::Open(path, OpenMode::kReadOnly);
  project::ProjectCounts counts;
  std::vector<project::SurveyRecord> surveys;
  std::vector<project::ComparisonRecord> comparisons;
  std::vector<project::QualityCounts> quality;
  int schema = 0;
  int64_t labels = 0, annotations = 0;
  project.Read([&] {  // every number below describes the same moment
    counts = project.Counts();
    surveys = project.Surveys();
    comparisons = project.Comparisons();
    for (const auto& c : comparisons) quality.push_back(project.CountQuality(c.id));
    schema = project.SchemaVersion();
    labels::LabelStore store(&project);  // read-only: no tables yet counts 0
    labels = store.CountLabels();
    annotations = store.CountAnnotations();
  });

  if (args.Flag("json")) {
    JsonWriter json;
    json.BeginObject().Field("project", path).Field("schema", schema);
    json.Key("surveys").BeginArray();
    for (const auto& s : surveys) {
      json.BeginObject()
          .Field("id", s.id)
          .Field("date", s.date)
          .Field("root", s.root)
          .Field("frames", s.frames)
          .Field("images_found", s.images_found)
          .Field("images_missing", s.images_missing)
          .Field("rejected", s.rejected)
          .Field("warnings", s.warnings)
          .Field("errors", s.errors)
          .EndObject();
    }
    json.EndArray();
    json.Key("comparisons").BeginArray();
    for (size_t i = 0; i < comparisons.size(); ++i) {
      const auto& c = comparisons[i];
      json.BeginObject()
          .Field("id", c.id)
          .Field("a", c.a)
          .Field("b", c.b)
          .Field("method", c.method)
          .Field("status", project::ComparisonStatusName(c.status))
          .Field("candidates", c.candidates)
          .Field("selected", c.selected)
          .Field("coverage", c.coverage)
          .Field("pairs", quality[i].total());
      WriteQuality(json, quality[i]);
      json.Field("time_s", c.time_s).EndObject();
    }
    json.EndArray();
    json.Field("alignments", counts.alignments).Field("viewsets", counts.viewsets);
    json.Field("pairs", counts.pairs);
    WriteQuality(json, counts.quality);
    json.Field("labels", labels).Field("annotations", annotations);
    json.EndObject();
    std::printf("%s\n", json.str().c_str());
    return kExitOk;
  }
  std::printf("project %s (schema %d)\n", path.c_str(), schema);
  std::printf("  surveys      %d\n", counts.surveys);
  for (const auto& s : surveys)
    std::printf("    %s  %6d frames  %s\n", s.id.c_str(), s.frames, s.root.c_str());
  std::printf("  comparisons  %d\n", counts.comparisons);
  for (size_t i = 0; i < comparisons.size(); ++i) {
    const auto& c = comparisons[i];
    std::printf("    #%lld  %s -> %s  %-9s %d pairs (%d precise, %d coarse, %d misaligned)\n",
                static_cast<long long>(c.id), c.a.c_str(), c.b.c_str(),
                project::ComparisonStatusName(c.status), quality[i].total(), quality[i].precise,
                quality[i].coarse, quality[i].misaligned);
  }
  std::printf("  pairs        %d (%d precise, %d coarse, %d misaligned)\n", counts.pairs,
              counts.quality.precise, counts.quality.coarse, counts.quality.misaligned);
  std::printf("  labels       %lld\n  annotations  %lld\n", static_cast<long long>(labels),
              static_cast<long long>(annotations));
  return kExitOk;
}

void PrintHelp() {
  std::printf(
      "usage: rivage-cli project create P.rivage SURVEY_OR_DIR...\n"
      "       rivage-cli project info P.rivage [--json]\n\n"
      "The project file: the surveys, comparisons and registered pairs of one lake.\n"
      "`rivage-cli project create --help` and `rivage-cli project info --help` say more.\n");
}

}  // namespace

int RunProject(int argc, char** argv) {
  if (argc < 1 || !std::strcmp(argv[0], "--help") || !std::strcmp(argv[0], "-h")) {
    PrintHelp();
    return argc < 1 ? kExitUsage : kExitOk;
  }
  if (!std::strcmp(argv[0], "create")) return RunProjectCreate(argc - 1, argv + 1);
  if (!std::strcmp(argv[0], "info")) return RunProjectInfo(argc - 1, argv + 1);
  std::fprintf(stderr, "rivage-cli project: unknown command '%s'\n\n", argv[0]);
  PrintHelp();
  return kExitUsage;
}

}  // namespace rivage::cli
