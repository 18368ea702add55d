#include <cstdio>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "core/survey/frame_image.h"
#include "core/survey/survey_loader.h"
#include "core/util/json_writer.h"
#include "core/util/text.h"

namespace rivage::cli {
namespace {

std::string FlagList(uint32_t flags) {
  std::string out;
  for (FrameFlag flag : kAllFrameFlags) {
    if (!(flags & flag)) continue;
    if (!out.empty()) out += ',';
    out += FrameFlagName(flag);
  }
  return out;
}

}  // namespace

int RunInfo(int argc, char** argv) {
  ArgParser args("info SURVEY_DIR",
                 "Imports a survey folder and reports what it holds and every problem found.");
  args.AddPositional("SURVEY_DIR",
                     "a Symphony Lake survey folder (YYMMDD) or a generic survey folder");
  args.AddFlag("json", "print one JSON object instead of text");
  args.AddFlag("frames", "with --json, add frame_list: one object per frame");
  args.AddFlag("verify-images",
               "check that every image file is a whole JPEG (reads its first and last bytes)");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;

  ImportReport report;
  Survey survey = LoadSurvey(args.positional()[0], &report);
  if (args.Flag("verify-images")) {
    ProgressBar bar("verifying images");
    Feedback feedback([&bar](double f, const std::string& m) { bar.Update(f, m); });
    VerifyFrameImages(&survey, &report, &feedback);
  }
  const auto& diags = report.diagnostics;

  if (args.Flag("json")) {
    JsonWriter json;
    json.BeginObject();
    json.Field("id", survey.id);
    json.Key("date");
    survey.date ? json.Value(survey.date->ToIso()) : json.Null();
    WriteImportCountsJson(json, report, static_cast<int>(survey.frames.size()));
    if (!survey.frames.empty()) {
      json.Field("duration_s", survey.frames.back().t - survey.frames.front().t);
    }
    const CameraModel& c = survey.camera;
    json.Key("camera")
        .BeginObject()
        .Field("width", c.width)
        .Field("height", c.height)
        .Field("fx", c.fx)
        .Field("fy", c.fy)
        .Field("cx", c.cx)
        .Field("cy", c.cy)
        .Field("k1", c.k1)
        .Field("k2", c.k2)
        .Field("p1", c.p1)
        .Field("p2", c.p2)
        .Field("k3", c.k3)
        .EndObject();
    json.Key("origin")
        .BeginObject()
        .Field("utm_zone", survey.origin.utm_zone)
        .Field("easting", survey.origin.easting)
        .Field("northing", survey.origin.northing)
        .EndObject();
    WriteDiagnosticsJson(json, "warnings", diags.warnings());
    WriteDiagnosticsJson(json, "errors", diags.errors());
    if (args.Flag("frames")) {
      json.Key("frame_list").BeginArray();
      for (const Frame& f : survey.frames) {
        const Eigen::Vector3d dir = survey.ViewDirection(f);
        json.BeginObject()
            .Field("seq", static_cast<int64_t>(f.seq))
            .Field("t", f.t)
            .Field("x", f.x)
            .Field("y", f.y)
            .Field("yaw", f.theta)
            .Field("pan", f.pan)
            .Field("tilt", f.tilt)
            .Field("valid", f.valid())
            .Field("flags", FlagList(f.flags))
            .Field("image", f.image);
        json.Key("view_dir").BeginArray().Value(dir.x()).Value(dir.y()).Value(dir.z()).EndArray();
        json.EndObject();
      }
      json.EndArray();
    }
    json.EndObject();
    std::fputs(json.str().c_str(), stdout);
  } else {
    std::printf("survey %s%s\n", survey.id.c_str(),
                survey.date ? (" (" + survey.date->ToIso() + ")").c_str() : "");
    std::printf("  source          %s\n", report.source.c_str());
    std::printf("  rows read       %d\n", report.rows);
    std::printf("  frames          %zu\n", survey.frames.size());
    std::printf("  rejected rows   %d\n", report.rejected);
    std::printf("  images          %d found, %d missing\n", report.images_found,
                report.images_missing);
    std::printf("  flagged frames  %d\n", report.flagged);
    for (const auto& [name, count] : report.flag_counts)
      std::printf("    %-20s %d\n", name.c_str(), count);
    for (const Diagnostic& d : diags.errors()) std::fprintf(stderr, "%s\n", d.ToString().c_str());
    for (const Diagnostic& d : diags.warnings()) std::fprintf(stderr, "%s\n", d.ToString().c_str());
  }
  return diags.HasErrors() ? kExitInputProblems : kExitOk;
}

}  // namespace rivage::cli
