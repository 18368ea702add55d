#pragma once

#include <string>

#include "core/geometry/symphony_pose.h"
#include "core/survey/import_report.h"
#include "core/survey/survey.h"

namespace rivage {

struct SymphonyImportOptions {
  // Stat the image files (one directory listing per NNNN folder, no decoding).
  bool check_images = true;
  // A frame is set on a side when | |pan| - 1.569978 | <= this (radians).
  double pan_tolerance = 1e-3;
  // Tilt farther than this from the survey tilt 0.199948 is flagged (camera not yet set).
  double tilt_tolerance = 0.02;
  // The lake-centre origin of the dataset's own tools.
  GeoOrigin origin{kSymphonyUtmZone, true, kSymphonyOriginEasting, kSymphonyOriginNorthing};

  void Check() const;
};

// The CSV file of a Symphony survey folder ("image_auxilliary.csv", or the spelling
// "image_auxiliary.csv"); empty when neither exists.
std::string FindSymphonyCsv(const std::string& survey_dir);

// Image path of a sequence number, relative to the survey folder: NNNN/MMMM.jpg with
// NNNN = seq / 1000 and MMMM = seq % 1000.
std::string SymphonyImagePath(seq_t seq);

// Parses the CSV text. Rows that cannot be read are reported (file and line) and skipped;
// readable rows become frames, flagged where unusable. Never throws on bad content.
void ParseSymphonyCsv(const std::string& text, const std::string& file_name,
                      const SymphonyImportOptions& options, Survey* survey, ImportReport* report);

// Reads a whole survey folder. Throws rivage::Error (naming the path) only when the folder
// or its CSV cannot be read at all; everything else goes into the report.
Survey ImportSymphonySurvey(const std::string& survey_dir, const SymphonyImportOptions& options,
                            ImportReport* report);

// Writes frames back in the dataset's CSV format (16 columns), e.g. for simulated surveys.
std::string FormatSymphonyCsv(const Survey& survey);

}  // namespace rivage
