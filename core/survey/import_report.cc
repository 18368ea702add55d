#include "core/survey/import_report.h"

#include "core/util/json_writer.h"

namespace rivage {

void CountFrames(const std::vector<Frame>& frames, ImportReport* report) {
  report->images_found = report->images_missing = report->flagged = 0;
  report->flag_counts.clear();
  for (const Frame& f : frames) {
    if (f.has_image())
      ++report->images_found;
    else
      ++report->images_missing;
    if (!f.valid()) ++report->flagged;
    for (FrameFlag flag : kAllFrameFlags)
      if (f.flags & flag) ++report->flag_counts[FrameFlagName(flag)];
  }
}

void WriteImportCountsJson(JsonWriter& json, const ImportReport& report, int frames) {
  json.Field("source", report.source);
  json.Field("rows", report.rows);
  json.Field("frames", frames);
  json.Field("rejected", report.rejected);
  json.Field("images_found", report.images_found);
  json.Field("images_missing", report.images_missing);
  json.Key("flagged").BeginObject().Field("total", report.flagged);
  for (const auto& [name, count] : report.flag_counts) json.Field(name, count);
  json.EndObject();
  json.Key("rejected_reasons").BeginObject();
  for (const auto& [name, count] : report.rejected_counts) json.Field(name, count);
  json.EndObject();
}

void WriteDiagnosticsJson(JsonWriter& json, const char* key, const std::vector<Diagnostic>& list) {
  json.Key(key).BeginArray();
  for (const Diagnostic& d : list) {
    json.BeginObject()
        .Field("file", d.file)
        .Field("line", d.line)
        .Field("message", d.message)
        .EndObject();
  }
  json.EndArray();
}

}  // namespace rivage
