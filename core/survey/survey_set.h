#pragma once

#include <string>
#include <vector>

#include "core/survey/import_report.h"
#include "core/survey/survey.h"

namespace rivage {

// Surveys opened together: a single survey folder, or a folder whose sub-folders are surveys
// (a dataset root or a project's data folder). Sorted by date, then id.
struct SurveySet {
  std::vector<Survey> surveys;
  std::vector<ImportReport> reports;  // one per survey, same order
  // Sub-folders that looked like surveys but failed to import: "path: reason".
  std::vector<std::string> failures;
};

// Throws rivage::Error when `path` is not a folder or holds no survey at all.
SurveySet LoadSurveySet(const std::string& path);

}  // namespace rivage
