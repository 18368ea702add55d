#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/survey/frame.h"
#include "core/util/diagnostics.h"

namespace rivage {

class JsonWriter;

// What an import read, kept and refused, and why: shown by `rivage-cli info` and the GUI.
struct ImportReport {
  std::string source;  // the file read
  int rows = 0;        // data rows seen (comments and blank lines excluded)
  int rejected = 0;    // rows refused (malformed, non-finite values)
  int images_found = 0;
  int images_missing = 0;
  int flagged = 0;                             // frames with at least one flag
  std::map<std::string, int> flag_counts;      // flag name -> frames
  std::map<std::string, int> rejected_counts;  // reason -> rows
  Diagnostics diagnostics;
};

// Sets images_found, images_missing, flagged and flag_counts from the frames' flags (the
// counts are derived, never kept by hand).
void CountFrames(const std::vector<Frame>& frames, ImportReport* report);

// Into an open JSON object, the report's counts as `rivage-cli info --json` prints them:
// source, rows, frames, rejected, images_found, images_missing, flagged (total and per flag),
// rejected_reasons.
void WriteImportCountsJson(JsonWriter& json, const ImportReport& report, int frames);
// `key`: [{"file", "line", "message"}, ...].
void WriteDiagnosticsJson(JsonWriter& json, const char* key, const std::vector<Diagnostic>& list);

}  // namespace rivage
