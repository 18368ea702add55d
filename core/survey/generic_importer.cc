#include "core/survey/generic_importer.h"

#include <cmath>
#include <map>

#include "core/survey/import_checks.h"
#include "core/survey/utm.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"
#include "core/util/text_file.h"

namespace rivage {

void ParseGenericCamera(std::string_view text, const std::string& path, CameraModel* camera,
                        ImportReport* report) {
  double width = camera->width, height = camera->height;
  std::map<std::string, double*> keys = {
      {"width", nullptr},  {"height", nullptr}, {"fx", &camera->fx}, {"fy", &camera->fy},
      {"cx", &camera->cx}, {"cy", &camera->cy}, {"k1", &camera->k1}, {"k2", &camera->k2},
      {"p1", &camera->p1}, {"p2", &camera->p2}, {"k3", &camera->k3}};
  ForEachLine(text, [&](std::string_view raw, int line_number) {
    const std::string_view line = Trim(raw);
    if (line.empty() || line.front() == '#') return;
    const size_t eq = line.find('=');
    const std::string key = ToLower(Trim(line.substr(0, eq)));
    std::optional<double> value;
    if (eq != std::string_view::npos) value = ParseDouble(line.substr(eq + 1));
    auto it = keys.find(key);
    if (it == keys.end()) {
      report->diagnostics.Warn(path, line_number, "unknown camera key '" + key + "' ignored");
    } else if (!value.has_value() || !std::isfinite(value.value_or(0.0))) {
      report->diagnostics.Fail(path, line_number, "camera key '" + key + "' needs a finite number");
    } else if (key == "width") {
      width = *value;
    } else if (key == "height") {
      height = *value;
    } else {
      *it->second = *value;
    }
  });
  const std::string problem =
      CameraProblem(width, height, camera->fx, camera->fy, camera->cx, camera->cy);
  if (!problem.empty()) {
    report->diagnostics.Warn(
        path, 0,
        "implausible camera intrinsics (" + problem + "); using the Axis P5512-E defaults");
    *camera = CameraModel::SymphonyAxis();
    return;
  }
  camera->width = static_cast<int>(width);
  camera->height = static_cast<int>(height);
}

Survey ImportGenericSurvey(const std::string& survey_dir, const GenericImportOptions& options,
                           ImportReport* report) {
  options.Check();
  const std::string csv = JoinPath(survey_dir, kGenericSurveyCsv);
  Survey survey;
  survey.root = survey_dir;
  while (survey.root.size() > 1 && survey.root.back() == '/') survey.root.pop_back();
  const size_t slash = survey.root.find_last_of('/');
  survey.id = slash == std::string::npos ? survey.root : survey.root.substr(slash + 1);
  survey.date = DateFromSurveyId(survey.id);
  const std::string camera_path = JoinPath(survey_dir, kGenericCameraFile);
  if (FileExists(camera_path))
    ParseGenericCamera(ReadTextTable(camera_path), camera_path, &survey.camera, report);
  else
    report->diagnostics.Warn(camera_path, 0, "no camera.txt: assuming the Axis P5512-E intrinsics");
  ParseGenericCsv(ReadTextTable(csv), csv, options, &survey, report);
  return survey;
}

void ParseGenericCsv(std::string_view text, const std::string& csv,
                     const GenericImportOptions& options, Survey* out, ImportReport* report) {
  Survey& survey = *out;
  report->source = csv;
  DuplicateSeqs seqs;
  std::map<std::string, int> image_lines;
  std::vector<std::string_view> fields;
  std::map<std::string, int> column;
  bool have_header = false, latlon = false;
  bool yaw_degrees = false, pan_degrees = false, tilt_degrees = false;
  bool origin_set = options.has_origin;
  survey.origin = options.origin;
  const Frame* previous = nullptr;
  auto col = [&](const char* name) {
    auto it = column.find(name);
    return it == column.end() ? -1 : it->second;
  };
  ForEachLine(text, [&](std::string_view line, int line_number) {
    if (Trim(line).empty() || line.front() == '#') return;
    SplitFields(line, ',', &fields);
    if (!have_header) {
      for (size_t i = 0; i < fields.size(); ++i) column[ToLower(fields[i])] = static_cast<int>(i);
      have_header = true;
      latlon = col("lat") >= 0 && col("lon") >= 0;
      yaw_degrees = col("yaw_deg") >= 0;
      pan_degrees = col("pan_deg") >= 0;
      tilt_degrees = col("tilt_deg") >= 0;
      std::string missing;
      if (col("t") < 0) missing += " t";
      if (col("image") < 0) missing += " image";
      if (!latlon && (col("x") < 0 || col("y") < 0)) missing += " x,y (or lat,lon)";
      if (!missing.empty())
        throw Error(csv + ":" + std::to_string(line_number) + ": header lacks the column(s)" +
                    missing);
      return;
    }
    ++report->rows;
    auto number = [&](const char* name, double fallback, bool* ok) -> double {
      const int c = col(name);
      if (c < 0) return fallback;
      if (c >= static_cast<int>(fields.size())) {
        report->diagnostics.Fail(csv, line_number,
                                 std::string("missing value for column '") + name + "'");
        *ok = false;
        return 0.0;
      }
      const auto v = ParseDouble(fields[c]);
      if (!v || !std::isfinite(*v)) {
        report->diagnostics.Fail(csv, line_number,
                                 std::string("column '") + name + "' is not a finite number: '" +
                                     std::string(fields[c]) + "'");
        *ok = false;
        return 0.0;
      }
      return *v;
    };
    bool ok = true;
    Frame f;
    f.source_line = line_number;
    f.t = number("t", 0.0, &ok);
    f.seq = report->rows - 1;
    if (const int c = col("seq"); c >= 0) {
      const double seq = number("seq", 0.0, &ok);
      if (ok && (seq < 0 || seq > 1e9 || seq != std::floor(seq))) {
        report->diagnostics.Fail(csv, line_number,
                                 StringPrintf("column 'seq' is not an image number: %g", seq));
        ok = false;
      }
      if (ok) f.seq = static_cast<seq_t>(seq);
    }
    if (latlon) {
      const double lat = number("lat", 0.0, &ok), lon = number("lon", 0.0, &ok);
      if (ok && (std::abs(lat) > 90 || std::abs(lon) > 180)) {
        report->diagnostics.Fail(csv, line_number,
                                 StringPrintf("lat, lon %g, %g is not a place on Earth", lat, lon));
        ok = false;
      }
      if (ok) {
        double e = 0, n = 0;
        const int zone = LatLonToUtm(lat, lon, origin_set ? survey.origin.utm_zone : 0, &e, &n);
        if (!origin_set) {
          survey.origin = GeoOrigin{zone, lat >= 0, std::round(e / 100.0) * 100.0,
                                    std::round(n / 100.0) * 100.0};
          origin_set = true;
        }
        f.x = e - survey.origin.easting;
        f.y = n - survey.origin.northing;
        // The survey is projected in its first position's UTM zone, which diverges 90° of
        // longitude away (the fuzzer's lon 96° against a first row at 6°: x = -inf).
        if (!(std::abs(f.x) <= kMaxCoordinateM && std::abs(f.y) <= kMaxCoordinateM)) {
          report->diagnostics.Fail(
              csv, line_number,
              StringPrintf("lat, lon %g, %g is too far from the survey's first position (UTM "
                           "zone %d) to be mapped with it",
                           lat, lon, survey.origin.utm_zone));
          ok = false;
        }
      }
    } else {
      f.x = number("x", 0.0, &ok);
      f.y = number("y", 0.0, &ok);
      if (ok && (std::abs(f.x) > kMaxCoordinateM || std::abs(f.y) > kMaxCoordinateM)) {
        report->diagnostics.Fail(
            csv, line_number,
            StringPrintf("position %g, %g is beyond %g m", f.x, f.y, kMaxCoordinateM));
        ok = false;
      }
    }
    const double to_rad = M_PI / 180.0;
    f.theta = yaw_degrees ? number("yaw_deg", 0.0, &ok) * to_rad : number("yaw", 0.0, &ok);
    f.pan = pan_degrees ? number("pan_deg", 0.0, &ok) * to_rad : number("pan", 0.0, &ok);
    f.tilt = tilt_degrees ? number("tilt_deg", 0.0, &ok) * to_rad : number("tilt", 0.0, &ok);
    f.omega = number("omega", 0.0, &ok);
    const int ic = col("image");
    if (ic < static_cast<int>(fields.size()) && !fields[ic].empty())
      f.image = std::string(fields[ic]);
    else {
      report->diagnostics.Fail(csv, line_number, "missing value for column 'image'");
      ok = false;
    }
    if (!ok) {
      ++report->rejected;
      ++report->rejected_counts["bad_value"];
      return;
    }
    // Two rows naming one image (or one seq) would make SLAM use that image twice.
    const auto [image_it, new_image] = image_lines.emplace(f.image, line_number);
    const int seq_line = col("seq") >= 0 ? seqs.FirstLine(f.seq, line_number) : 0;
    if (!new_image || seq_line != 0) {
      report->diagnostics.Fail(csv, line_number,
                               !new_image ? StringPrintf("duplicate image %s (also on line %d)",
                                                         f.image.c_str(), image_it->second)
                                          : StringPrintf("duplicate seq %lld (also on line %d)",
                                                         static_cast<long long>(f.seq), seq_line));
      ++report->rejected;
      ++report->rejected_counts["duplicate"];
      return;
    }
    if (previous != nullptr) {
      if (f.x == previous->x && f.y == previous->y) f.flags |= kFlagGpsRepeat;
      if (f.t <= previous->t) {
        f.flags |= kFlagTimeNotMonotonic;
        report->diagnostics.Warn(csv, line_number, "time is not after the previous row's");
      }
    }
    if (options.check_images && !FileExists(survey.ImagePath(f))) f.flags |= kFlagImageMissing;
    survey.frames.push_back(std::move(f));
    previous = &survey.frames.back();
  });
  if (!have_header) throw Error(csv + ": empty file (no header line)");
  CountFrames(survey.frames, report);
}

}  // namespace rivage
