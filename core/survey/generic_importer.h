#pragma once

#include <string>
#include <string_view>

#include "core/survey/import_report.h"
#include "core/survey/survey.h"

namespace rivage {

inline constexpr const char* kGenericSurveyCsv = "survey.csv";
inline constexpr const char* kGenericCameraFile = "camera.txt";

// Rivage's generic survey format (docs/data-formats.md): a folder with survey.csv, whose
// header names its columns, an optional camera.txt of `key = value` intrinsics, and images
// anywhere below the folder. Positions are either local metres (x, y) or WGS84 degrees
// (lat, lon), converted to UTM; yaw in degrees or radians by column name.
struct GenericImportOptions {
  bool check_images = true;
  // Local origin for lat/lon surveys; when unset, the first frame's UTM position (rounded to
  // 100 m) in its zone.
  bool has_origin = false;
  GeoOrigin origin;

  void Check() const {}
};

Survey ImportGenericSurvey(const std::string& survey_dir, const GenericImportOptions& options,
                           ImportReport* report);

// The two parsers ImportGenericSurvey runs on the files' text (`path` / `csv` name the file in
// diagnostics). camera.txt: one `key = value` per line, '#' comments; implausible intrinsics
// are reported and replaced by the Axis defaults. survey.csv: appends the frames to `survey`
// (whose root, id and camera are set) and counts them in `report`; throws rivage::Error for a
// missing header or header columns.
void ParseGenericCamera(std::string_view text, const std::string& path, CameraModel* camera,
                        ImportReport* report);
void ParseGenericCsv(std::string_view text, const std::string& csv,
                     const GenericImportOptions& options, Survey* survey, ImportReport* report);

}  // namespace rivage
