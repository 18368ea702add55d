#include "core/project/survey_import.h"

#include <filesystem>

#include "core/project/project.h"
#include "core/survey/survey_set.h"
#include "core/util/error.h"
#include "core/util/feedback.h"
#include "core/util/json_writer.h"

namespace rivage::project {
namespace {

std::string AbsoluteFolder(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  return ec ? path : absolute.lexically_normal().string();
}

}  // namespace

std::string ImportReportJson(const Survey& survey, const ImportReport& report) {
  JsonWriter json(false);
  json.BeginObject();
  WriteImportCountsJson(json, report, static_cast<int>(survey.frames.size()));
  WriteDiagnosticsJson(json, "warnings", report.diagnostics.warnings());
  WriteDiagnosticsJson(json, "errors", report.diagnostics.errors());
  json.EndObject();
  return json.str();
}

SurveyRecord MakeSurveyRecord(const Survey& survey, const ImportReport& report) {
  SurveyRecord r;
  r.id = survey.id;
  r.root = AbsoluteFolder(survey.root);
  r.date = survey.date ? survey.date->ToIso() : std::string();
  r.source = report.source;
  r.rows = report.rows;
  r.frames = static_cast<int>(survey.frames.size());
  r.rejected = report.rejected;
  r.images_found = report.images_found;
  r.images_missing = report.images_missing;
  r.flagged = report.flagged;
  r.warnings = static_cast<int>(report.diagnostics.warnings().size());
  r.errors = static_cast<int>(report.diagnostics.errors().size());
  r.report_json = ImportReportJson(survey, report);
  return r;
}

ImportOutcome ImportSurveys(Project* project, const std::vector<std::string>& paths,
                            Feedback* feedback) {
  ImportOutcome outcome;
  for (size_t i = 0; i < paths.size(); ++i) {
    Feedback stage(feedback, static_cast<double>(i) / paths.size(),
                   static_cast<double>(i + 1) / paths.size());
    stage.ThrowIfCancelled();
    stage.SetProgress(0.0, "importing " + paths[i]);
    SurveySet set;
    try {
      set = LoadSurveySet(paths[i]);
    } catch (const Cancelled&) {
      throw;
    } catch (const Error& e) {
      outcome.failures.push_back(e.what());
      continue;
    }
    for (const std::string& failure : set.failures) outcome.failures.push_back(failure);
    for (size_t k = 0; k < set.surveys.size(); ++k) {
      stage.ThrowIfCancelled();
      const Survey& survey = set.surveys[k];
      const Diagnostics& diagnostics = set.reports[k].diagnostics;
      const std::string first_error =
          diagnostics.HasErrors() ? diagnostics.errors().front().ToString() : std::string();
      if (survey.frames.empty()) {
        outcome.failures.push_back(survey.root + ": survey " + survey.id + " has no frame" +
                                   (first_error.empty() ? "" : " (" + first_error + ")"));
        continue;
      }
      const SurveyRecord record = MakeSurveyRecord(survey, set.reports[k]);
      const std::optional<SurveyRecord> known = project->FindSurvey(record.id);
      if (known && known->root != record.root) {
        outcome.failures.push_back(record.root + ": survey " + record.id +
                                   " is already in the project from " + known->root);
        continue;
      }
      project->StoreSurvey(record);
      outcome.imported.push_back(record.id);
      outcome.rejected_rows += record.rejected;
      if (record.errors > 0) {
        outcome.problems.push_back(record.id + ": " + std::to_string(record.errors) +
                                   " error(s), first: " + first_error);
      }
      stage.SetProgress(static_cast<double>(k + 1) / set.surveys.size(), "imported " + record.id);
    }
  }
  return outcome;
}

}  // namespace rivage::project
