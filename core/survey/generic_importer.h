#pragma once

#include <string>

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

}  // namespace rivage
