#include "core/survey/symphony_importer.h"

#include <dirent.h>

#include <cmath>
#include <unordered_set>

#include "core/survey/import_checks.h"
#include "core/survey/survey_loader.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"
#include "core/util/text_file.h"

namespace rivage {
namespace {

constexpr const char* kColumns[] = {"t_sec",  "seq",   "x",       "y",  "theta", "pan",
                                    "tilt",   "fx",    "fy",      "cx", "cy",    "width",
                                    "height", "omega", "battery", "rc"};
constexpr int kMinColumns = 14;
constexpr int kMaxColumns = 16;

std::string BaseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Lists the existing image sequence numbers under the folders the frames refer to.
std::unordered_set<seq_t> ListImages(const std::string& root, const std::vector<Frame>& frames) {
  std::unordered_set<seq_t> folders, found;
  for (const Frame& f : frames) folders.insert(f.seq / 1000);
  for (seq_t folder : folders) {
    const std::string dir = JoinPath(root, StringPrintf("%04lld", static_cast<long long>(folder)));
    DIR* d = ::opendir(dir.c_str());
    if (d == nullptr) continue;
    while (const dirent* e = ::readdir(d)) {
      const std::string_view name(e->d_name);
      if (name.size() != 8 || !EndsWith(name, ".jpg")) continue;
      if (const auto n = ParseInteger(name.substr(0, 4))) found.insert(folder * 1000 + *n);
    }
    ::closedir(d);
  }
  return found;
}

}  // namespace

void SymphonyImportOptions::Check() const {
  RIVAGE_CHECK(pan_tolerance > 0 && pan_tolerance < 1,
               "SymphonyImportOptions.pan_tolerance must be in (0, 1)");
  RIVAGE_CHECK(tilt_tolerance > 0, "SymphonyImportOptions.tilt_tolerance must be positive");
}

std::string FindSymphonyCsv(const std::string& survey_dir) {
  for (const char* name : {"image_auxilliary.csv", "image_auxiliary.csv"}) {
    const std::string path = JoinPath(survey_dir, name);
    if (FileExists(path)) return path;
  }
  return {};
}

std::string SymphonyImagePath(seq_t seq) {
  return StringPrintf("%04lld/%04lld.jpg", static_cast<long long>(seq / 1000),
                      static_cast<long long>(seq % 1000));
}

void ParseSymphonyCsv(const std::string& text, const std::string& file_name,
                      const SymphonyImportOptions& options, Survey* survey, ImportReport* report) {
  options.Check();
  report->source = file_name;
  std::vector<std::string_view> fields;
  fields.reserve(kMaxColumns + 2);
  bool have_camera = false;
  const Frame* previous = nullptr;
  DuplicateSeqs seqs;
  auto reject = [&](int line, const std::string& reason, const std::string& message) {
    ++report->rejected;
    ++report->rejected_counts[reason];
    report->diagnostics.Fail(file_name, line, message);
  };
  ForEachLine(StripUtf8Bom(text), [&](std::string_view line, int line_number) {
    if (Trim(line).empty() || line.front() == '%') return;
    ++report->rows;

    SplitFields(line, ',', &fields);
    if (fields.size() < kMinColumns || fields.size() > kMaxColumns) {
      reject(line_number, "wrong_column_count",
             StringPrintf("expected %d to %d comma-separated values, found %zu", kMinColumns,
                          kMaxColumns, fields.size()));
      return;
    }
    double values[kMaxColumns] = {};
    bool ok = true;
    for (size_t i = 0; i < fields.size() && ok; ++i) {
      const auto v = ParseDouble(fields[i]);
      if (!v) {
        reject(line_number, "not_a_number",
               StringPrintf("column %zu (%s) is not a number: '%.*s'", i + 1, kColumns[i],
                            static_cast<int>(std::min<size_t>(fields[i].size(), 40)),
                            fields[i].data()));
        ok = false;
      } else if (!std::isfinite(*v)) {
        reject(line_number, "non_finite",
               StringPrintf("column %zu (%s) is not finite: '%.*s'", i + 1, kColumns[i],
                            static_cast<int>(fields[i].size()), fields[i].data()));
        ok = false;
      } else {
        values[i] = *v;
      }
    }
    if (!ok) return;
    const double seq_value = values[1];
    if (seq_value < 0 || seq_value != std::floor(seq_value) || seq_value > 1e9) {
      reject(line_number, "bad_seq",
             StringPrintf("column 2 (seq) is not an image number: %g", seq_value));
      return;
    }
    if (std::abs(values[2]) > kMaxCoordinateM || std::abs(values[3]) > kMaxCoordinateM) {
      reject(line_number, "implausible_position",
             StringPrintf("position %g, %g is beyond %g m: not a UTM position", values[2],
                          values[3], kMaxCoordinateM));
      return;
    }
    if (const int first = seqs.FirstLine(static_cast<seq_t>(seq_value), line_number)) {
      reject(line_number, "duplicate_seq",
             StringPrintf("duplicate seq %.0f (also on line %d): two rows for one image", seq_value,
                          first));
      return;
    }

    Frame f;
    f.t = values[0];
    f.seq = static_cast<seq_t>(seq_value);
    f.x = values[2] - options.origin.easting;
    f.y = values[3] - options.origin.northing;
    f.theta = values[4];
    f.pan = values[5];
    f.tilt = values[6];
    f.omega = values[13];
    f.battery = fields.size() > 14 ? values[14] : 0.0;
    f.rc = fields.size() > 15 ? values[15] : 0.0;
    f.source_line = line_number;
    f.image = SymphonyImagePath(f.seq);
    if (!have_camera) {
      CameraModel& c = survey->camera;
      c.fx = values[7];
      c.fy = values[8];
      c.cx = values[9];
      c.cy = values[10];
      have_camera = true;
      const std::string problem =
          CameraProblem(values[11], values[12], values[7], values[8], values[9], values[10]);
      if (problem.empty()) {
        c.width = static_cast<int>(values[11]);
        c.height = static_cast<int>(values[12]);
      } else {
        report->diagnostics.Warn(
            file_name, line_number,
            "implausible camera intrinsics (" + problem + "); using the Axis P5512-E defaults");
        survey->camera = CameraModel::SymphonyAxis();
      }
    }
    if (std::abs(std::abs(f.pan) - kSymphonyPanStarboard) > options.pan_tolerance)
      f.flags |= kFlagCameraMoving;
    if (std::abs(f.tilt - kSymphonyTilt) > options.tilt_tolerance) f.flags |= kFlagTiltUnset;
    if (previous != nullptr) {
      if (f.x == previous->x && f.y == previous->y) f.flags |= kFlagGpsRepeat;
      if (f.t <= previous->t) {
        f.flags |= kFlagTimeNotMonotonic;
        report->diagnostics.Warn(
            file_name, line_number,
            StringPrintf("time %.3f is not after the previous row's %.3f (line %d)", f.t,
                         previous->t, previous->source_line));
      }
    }
    survey->frames.push_back(std::move(f));
    previous = &survey->frames.back();
  });
  if (report->rows == 0) report->diagnostics.Fail(file_name, 0, "no data rows");
}

Survey ImportSymphonySurvey(const std::string& survey_dir, const SymphonyImportOptions& options,
                            ImportReport* report) {
  if (const std::string why = NotAFolderReason(survey_dir); !why.empty())
    throw Error(survey_dir + ": " + why + " (a survey is a folder)");
  const std::string csv = FindSymphonyCsv(survey_dir);
  if (csv.empty())
    throw Error(survey_dir + ": no image_auxilliary.csv (nor image_auxiliary.csv) in this folder");
  Survey survey;
  std::string root = survey_dir;
  while (root.size() > 1 && root.back() == '/') root.pop_back();
  survey.root = root;
  survey.id = BaseName(root);
  survey.date = DateFromSurveyId(survey.id);
  survey.origin = options.origin;
  if (!survey.date)
    report->diagnostics.Warn(survey_dir, 0, "folder name is not a YYMMDD date; survey has no date");
  ParseSymphonyCsv(ReadTextTable(csv), csv, options, &survey, report);
  survey.frames.shrink_to_fit();

  if (options.check_images) {
    const auto images = ListImages(root, survey.frames);
    for (Frame& f : survey.frames) {
      if (!images.count(f.seq)) f.flags |= kFlagImageMissing;
    }
  }
  CountFrames(survey.frames, report);
  if (report->images_missing > 0 && options.check_images)
    report->diagnostics.Warn(root, 0,
                             MissingImagesMessage(report->images_missing, survey.frames.size()));
  return survey;
}

std::string FormatSymphonyCsv(const Survey& survey) {
  std::string out = "%t_sec,seq,x,y,theta,pan,tilt,fx,fy,cx,cy,width,height,omega,battery,rc\n";
  out.reserve(out.size() + survey.frames.size() * 160);
  const CameraModel& c = survey.camera;
  for (const Frame& f : survey.frames) {
    out += StringPrintf(
        "%.6f,%lld.000000,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d.000000,%d.000000,%.6f,%."
        "6f,%.6f\n",
        f.t, static_cast<long long>(f.seq), f.x + survey.origin.easting,
        f.y + survey.origin.northing, f.theta, f.pan, f.tilt, c.fx, c.fy, c.cx, c.cy, c.width,
        c.height, f.omega, f.battery, f.rc);
  }
  return out;
}

}  // namespace rivage
