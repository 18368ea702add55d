#pragma once

#include <string>

#include "core/survey/import_report.h"
#include "core/survey/survey.h"

namespace rivage {

// Opens a survey folder of any supported layout: the Symphony Lake Dataset
// (image_auxilliary.csv) or Rivage's generic format (survey.csv, docs/data-formats.md).
// Throws rivage::Error naming the folder when it is neither.
Survey LoadSurvey(const std::string& survey_dir, ImportReport* report);

// Empty when `path` is a folder, else why not, for a message: "no such folder", "a file, not
// a folder", "a FIFO, not a folder", "a loop of symbolic links", ...
std::string NotAFolderReason(const std::string& path);

}  // namespace rivage
