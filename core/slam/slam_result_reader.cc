#include "core/slam/slam_result_reader.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace rivage::slam {
namespace {

// Calls `row(fields, line)` for each data line of a CSV whose first line names the columns.
template <typename RowFn>
std::map<std::string, int> ParseCsv(std::string_view text, const std::string& path, RowFn row) {
  std::map<std::string, int> columns;
  std::vector<std::string_view> fields;
  ForEachLine(text, [&](std::string_view line, int line_number) {
    if (Trim(line).empty()) return;
    if (line.front() == '%' || line.front() == '#') line.remove_prefix(1);
    SplitFields(line, ',', &fields);
    if (columns.empty()) {
      for (size_t i = 0; i < fields.size(); ++i)
        columns[std::string(fields[i])] = static_cast<int>(i);
      return;
    }
    row(columns, fields, line_number);
  });
  if (columns.empty()) throw Error(path + ": empty file (no header)");
  return columns;
}

// `allow_nan`: the field may be "nan" (rivage-cli slam writes it for the reprojection error of
// a frame without observations).
double Number(const std::map<std::string, int>& columns,
              const std::vector<std::string_view>& fields, const char* name,
              const std::string& path, int line, bool allow_nan = false) {
  const auto it = columns.find(name);
  if (it == columns.end()) throw Error(path + ": no column '" + name + "' in the header");
  if (it->second >= static_cast<int>(fields.size()))
    throw Error(path + ":" + std::to_string(line) + ": missing value for '" + name + "'");
  const auto v = ParseDouble(fields[it->second]);
  if (!v || (!std::isfinite(*v) && !(allow_nan && std::isnan(*v))))
    throw Error(path + ":" + std::to_string(line) + ": '" + name + "' is not a finite number: '" +
                std::string(fields[it->second]) + "'");
  return *v;
}

// A number that must fit an integer column (seq, id, count): beyond ±1e15 the cast would
// overflow (fuzzing found 1e300 as a seq).
double IntegerNumber(const std::map<std::string, int>& columns,
                     const std::vector<std::string_view>& fields, const char* name,
                     const std::string& path, int line) {
  const double v = Number(columns, fields, name, path, line);
  if (std::abs(v) > 1e15)
    throw Error(path + ":" + std::to_string(line) + ": '" + name +
                "' is out of range: " + std::string(fields[columns.at(name)]));
  return v;
}

// Mean of a per-frame error over all observations (frames weighted by their count).
double ObservationWeightedMean(const std::vector<SlamPoseRow>& poses, double SlamPoseRow::*error) {
  double sum = 0.0;
  long n = 0;
  for (const SlamPoseRow& p : poses) {
    if (p.observations <= 0 || !std::isfinite(p.*error)) continue;  // frames seeing no landmark
    sum += p.*error * p.observations;
    n += p.observations;
  }
  return n > 0 ? sum / n : 0.0;
}

}  // namespace

double SlamMap::MeanReprojectionBefore() const {
  return ObservationWeightedMean(poses, &SlamPoseRow::reproj_before_px);
}

double SlamMap::MeanReprojectionAfter() const {
  return ObservationWeightedMean(poses, &SlamPoseRow::reproj_after_px);
}

std::string SlamDirOf(const std::string& survey_dir) { return JoinPath(survey_dir, "slam"); }

bool HasSlamMap(const std::string& slam_dir) {
  return FileExists(JoinPath(slam_dir, "poses.csv")) &&
         FileExists(JoinPath(slam_dir, "landmarks.csv"));
}

SlamMap ReadSlamMap(const std::string& slam_dir) {
  const std::string poses = ReadTextFile(JoinPath(slam_dir, "poses.csv"));
  return ParseSlamMap(slam_dir, poses, ReadTextFile(JoinPath(slam_dir, "landmarks.csv")));
}

SlamMap ParseSlamMap(const std::string& slam_dir, std::string_view poses_csv,
                     std::string_view landmarks_csv) {
  SlamMap map;
  map.dir = slam_dir;
  const std::string poses = JoinPath(slam_dir, "poses.csv");
  ParseCsv(poses_csv, poses, [&](const auto& c, const auto& f, int line) {
    SlamPoseRow p;
    p.seq = static_cast<seq_t>(IntegerNumber(c, f, "seq", poses, line));
    p.t = Number(c, f, "t", poses, line);
    p.position = {Number(c, f, "x", poses, line), Number(c, f, "y", poses, line),
                  Number(c, f, "z", poses, line)};
    p.yaw = Number(c, f, "yaw", poses, line);
    p.gps_x = Number(c, f, "gps_x", poses, line);
    p.gps_y = Number(c, f, "gps_y", poses, line);
    p.observations =
        static_cast<int>(std::clamp(IntegerNumber(c, f, "observations", poses, line), -1e9, 1e9));
    p.reproj_before_px = Number(c, f, "reproj_before_px", poses, line, true);
    p.reproj_after_px = Number(c, f, "reproj_after_px", poses, line, true);
    map.poses.push_back(p);
  });
  const std::string landmarks = JoinPath(slam_dir, "landmarks.csv");
  ParseCsv(landmarks_csv, landmarks, [&](const auto& c, const auto& f, int line) {
    SlamLandmarkRow l;
    l.id = static_cast<int64_t>(IntegerNumber(c, f, "id", landmarks, line));
    l.point = {Number(c, f, "x", landmarks, line), Number(c, f, "y", landmarks, line),
               Number(c, f, "z", landmarks, line)};
    const auto it = c.find("class");
    if (it == c.end() || it->second >= static_cast<int>(f.size()))
      throw Error(landmarks + ":" + std::to_string(line) + ": missing 'class'");
    const std::string_view name = f[it->second];
    const auto cls = LandmarkClassFromName(name);
    if (!cls || *cls == LandmarkClass::kUnknown)
      throw Error(landmarks + ":" + std::to_string(line) + ": unknown class '" + std::string(name) +
                  "'");
    l.cls = *cls;
    map.landmarks.push_back(std::move(l));
  });
  return map;
}

std::map<seq_t, std::vector<int64_t>> ReadSlamObservations(const std::string& slam_dir) {
  std::map<seq_t, std::vector<int64_t>> seen;
  const std::string tracks = JoinPath(slam_dir, "tracks.csv");
  ParseCsv(ReadTextFile(tracks), tracks, [&](const auto& c, const auto& f, int line) {
    const auto id = static_cast<int64_t>(IntegerNumber(c, f, "track_id", tracks, line));
    seen[static_cast<seq_t>(IntegerNumber(c, f, "seq", tracks, line))].push_back(id);
  });
  return seen;
}

}  // namespace rivage::slam
