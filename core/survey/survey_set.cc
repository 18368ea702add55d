#include "core/survey/survey_set.h"

#include <algorithm>
#include <filesystem>

#include "core/survey/generic_importer.h"
#include "core/survey/survey_loader.h"
#include "core/survey/symphony_importer.h"
#include "core/util/error.h"
#include "core/util/file.h"

namespace rivage {
namespace {

bool LooksLikeSurvey(const std::string& dir) {
  return !FindSymphonyCsv(dir).empty() || FileExists(JoinPath(dir, kGenericSurveyCsv));
}

}  // namespace

SurveySet LoadSurveySet(const std::string& path) {
  if (!IsDirectory(path)) throw Error(path + ": no such folder");
  SurveySet set;
  std::vector<std::string> dirs;
  if (LooksLikeSurvey(path)) {
    dirs.push_back(path);
  } else {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(path, ec)) {
      if (entry.is_directory() && LooksLikeSurvey(entry.path().string()))
        dirs.push_back(entry.path().string());
    }
    if (ec) throw Error(path + ": cannot list folder: " + ec.message());
    std::sort(dirs.begin(), dirs.end());
  }
  if (dirs.empty())
    throw Error(path +
                ": no survey here (expected image_auxilliary.csv or survey.csv, in this folder or "
                "its sub-folders)");
  for (const std::string& dir : dirs) {
    ImportReport report;
    try {
      Survey survey = LoadSurvey(dir, &report);
      set.surveys.push_back(std::move(survey));
      set.reports.push_back(std::move(report));
    } catch (const Error& e) {
      set.failures.push_back(e.what());
    }
  }
  if (set.surveys.empty()) throw Error(path + ": no survey could be read: " + set.failures.front());
  // Order by date (undated last), keeping reports aligned.
  std::vector<size_t> order(set.surveys.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const auto& da = set.surveys[a].date;
    const auto& db = set.surveys[b].date;
    const long ka = da ? da->DaysSinceEpoch() : 1L << 40, kb = db ? db->DaysSinceEpoch() : 1L << 40;
    return ka != kb ? ka < kb : set.surveys[a].id < set.surveys[b].id;
  });
  SurveySet sorted;
  sorted.failures = std::move(set.failures);
  for (size_t i : order) {
    sorted.surveys.push_back(std::move(set.surveys[i]));
    sorted.reports.push_back(std::move(set.reports[i]));
  }
  return sorted;
}

}  // namespace rivage
