#include "core/survey/survey_loader.h"

#include "core/survey/generic_importer.h"
#include "core/survey/symphony_importer.h"
#include "core/util/error.h"
#include "core/util/file.h"

namespace rivage {

Survey LoadSurvey(const std::string& survey_dir, ImportReport* report) {
  if (!IsDirectory(survey_dir)) throw Error(survey_dir + ": no such survey folder");
  if (!FindSymphonyCsv(survey_dir).empty())
    return ImportSymphonySurvey(survey_dir, SymphonyImportOptions(), report);
  if (FileExists(JoinPath(survey_dir, kGenericSurveyCsv)))
    return ImportGenericSurvey(survey_dir, GenericImportOptions(), report);
  throw Error(survey_dir + ": not a survey folder: it holds neither image_auxilliary.csv " +
              "(Symphony Lake Dataset) nor " + kGenericSurveyCsv + " (generic format)");
}

}  // namespace rivage
