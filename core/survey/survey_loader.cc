#include "core/survey/survey_loader.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "core/survey/generic_importer.h"
#include "core/survey/symphony_importer.h"
#include "core/util/error.h"
#include "core/util/file.h"

namespace rivage {

std::string NotAFolderReason(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return "no such folder";
    if (errno == ELOOP) return "a loop of symbolic links";
    return std::strerror(errno);
  }
  if (S_ISDIR(st.st_mode)) return {};
  if (S_ISREG(st.st_mode)) return "a file, not a folder";
  if (S_ISFIFO(st.st_mode)) return "a FIFO, not a folder";
  return "not a folder";
}

Survey LoadSurvey(const std::string& survey_dir, ImportReport* report) {
  if (const std::string why = NotAFolderReason(survey_dir); !why.empty())
    throw Error(survey_dir + ": " + why + " (a survey is a folder)");
  if (!FindSymphonyCsv(survey_dir).empty())
    return ImportSymphonySurvey(survey_dir, SymphonyImportOptions(), report);
  if (FileExists(JoinPath(survey_dir, kGenericSurveyCsv)))
    return ImportGenericSurvey(survey_dir, GenericImportOptions(), report);
  throw Error(survey_dir + ": not a survey folder: it holds neither image_auxilliary.csv " +
              "(Symphony Lake Dataset) nor " + kGenericSurveyCsv + " (generic format)");
}

}  // namespace rivage
