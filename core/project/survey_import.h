#pragma once

#include <string>
#include <vector>

#include "core/project/records.h"
#include "core/survey/import_report.h"
#include "core/survey/survey.h"

namespace rivage {
class Feedback;
}

namespace rivage::project {

class Project;

// The import report as one JSON object: source, rows, frames, rejected, images, flagged (total
// and per flag), rejected_reasons, warnings and errors ({"file", "line", "message"}).
std::string ImportReportJson(const Survey& survey, const ImportReport& report);
// Where the survey lives (its folder, made absolute) and what its import found.
SurveyRecord MakeSurveyRecord(const Survey& survey, const ImportReport& report);

struct ImportOutcome {
  std::vector<std::string> imported;  // survey ids, in the order stored
  // One line per survey (or argument) that could not be imported: "path: reason".
  std::vector<std::string> failures;
  // Imported surveys whose import found errors (rows refused, ...): "ID: N error(s), first:
  // FILE:LINE: message". The survey's record holds every one of them.
  std::vector<std::string> problems;
  int rejected_rows = 0;  // rows the importers refused, over the imported surveys
};

// Imports each path, a survey folder or a folder of survey folders (YYMMDD), into the project,
// one transaction per survey; a survey already in the project is updated when it comes from
// the same folder, refused when another folder holds the same id. A survey without a single
// usable frame is refused. Never throws for a bad
// survey (it goes to failures); throws rivage::Cancelled when cancelled.
ImportOutcome ImportSurveys(Project* project, const std::vector<std::string>& paths,
                            Feedback* feedback = nullptr);

}  // namespace rivage::project
