#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/labels/label.h"

namespace rivage::labels {

// labels.csv and labels.json (schema: docs/labels.md). Both carry every label of the history
// with a `latest` flag (derived on writing, ignored on reading); points are in pixels of
// each image with the image sizes beside them.

// The CSV text: a header line, then one RFC 4180 row per label.
std::string LabelsToCsv(const std::vector<Label>& history);
// Parses LabelsToCsv's format. Throws rivage::Error naming `source` and the line at fault.
std::vector<Label> LabelsFromCsv(std::string_view text, const std::string& source);

// {"format": "rivage-labels", "version": 1, "labels": [...]}
std::string LabelsToJson(const std::vector<Label>& history);
std::vector<Label> LabelsFromJson(std::string_view text, const std::string& source);

// Whole or not at all (temporary file + rename).
void WriteLabelsCsv(const std::string& path, const std::vector<Label>& history);
void WriteLabelsJson(const std::string& path, const std::vector<Label>& history);
std::vector<Label> ReadLabelsCsv(const std::string& path);
std::vector<Label> ReadLabelsJson(const std::string& path);

// CSV helpers shared by the export writers: a field quoted when it needs it, a double in its
// shortest exact form, and a parser of one CSV document into rows (quoted fields may hold
// commas, quotes and newlines; rows keep the line they start on).
std::string CsvField(std::string_view text);
std::string CsvNumber(double value);
struct CsvRow {
  int line = 0;
  std::vector<std::string> fields;
};
std::vector<CsvRow> ParseCsv(std::string_view text, const std::string& source);

// Correspondence points as text: "ax ay bx by;ax ay bx by" (labels.csv's points column).
std::string PointsToText(const std::vector<PointMatch>& points);
// Throws rivage::Error starting with `where` when a group is not four numbers.
std::vector<PointMatch> PointsFromText(const std::string& text, const std::string& where);

}  // namespace rivage::labels
