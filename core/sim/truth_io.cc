#include "core/sim/truth_io.h"

#include <cmath>
#include <map>
#include <optional>

#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace rivage {
namespace {

constexpr const char* kPosesHeader = "%seq,t,x,y,z,qw,qx,qy,qz,boat_x,boat_y,boat_yaw,pan,tilt";
constexpr const char* kChangesHeader = "%id,kind,x,y,z,radius,day,in_effect";
constexpr const char* kPointsHeader = "%seq,u,v,x,y,z,depth";

std::string TruthDir(const std::string& survey_dir) { return JoinPath(survey_dir, "truth"); }

// Calls `row(line_number, fields)` for each data line of a CSV with '%' comment lines.
template <typename RowFn>
void ForEachCsvRow(std::string_view text, RowFn row) {
  std::vector<std::string_view> fields;
  ForEachLine(text, [&](std::string_view line, int line_number) {
    if (Trim(line).empty() || line.front() == '%') return;
    SplitFields(line, ',', &fields);
    row(line_number, fields);
  });
}

double Number(const std::string& path, int line, const std::vector<std::string_view>& fields,
              size_t index, const char* name) {
  const auto v = ParseDouble(fields[index]);
  if (!v || !std::isfinite(*v))
    throw Error(StringPrintf(
        "%s:%d: column %zu (%s) is not a finite number: '%.*s'", path.c_str(), line, index + 1,
        name, static_cast<int>(std::min<size_t>(fields[index].size(), 40)), fields[index].data()));
  return *v;
}

void NeedColumns(const std::string& path, int line, const std::vector<std::string_view>& fields,
                 size_t count) {
  if (fields.size() != count)
    throw Error(StringPrintf("%s:%d: expected %zu comma-separated values, found %zu", path.c_str(),
                             line, count, fields.size()));
}

}  // namespace

int SurveyTruth::FindSeq(seq_t seq) const {
  for (size_t i = 0; i < poses.size(); ++i)
    if (poses[i].seq == seq) return static_cast<int>(i);
  return -1;
}

bool HasSurveyTruth(const std::string& survey_dir) {
  return FileExists(JoinPath(TruthDir(survey_dir), "poses.csv"));
}

SurveyTruth LoadSurveyTruth(const std::string& survey_dir) {
  const std::string dir = TruthDir(survey_dir);
  const std::string poses_path = JoinPath(dir, "poses.csv");
  if (!FileExists(poses_path)) throw Error(poses_path + ": no ground truth (file missing)");
  const std::string poses = ReadTextFile(poses_path);
  auto optional_file = [&](const char* name) -> std::optional<std::string> {
    const std::string path = JoinPath(dir, name);
    if (!FileExists(path)) return std::nullopt;
    return ReadTextFile(path);
  };
  const std::optional<std::string> scene = optional_file("scene.txt");
  const std::optional<std::string> changes = optional_file("changes.csv");
  return ParseSurveyTruth(dir, poses, scene, changes);
}

SurveyTruth ParseSurveyTruth(const std::string& dir, std::string_view poses_csv,
                             std::optional<std::string_view> scene_txt,
                             std::optional<std::string_view> changes_csv) {
  SurveyTruth truth;
  const std::string poses_path = JoinPath(dir, "poses.csv");
  static const char* kPoseNames[] = {"seq", "t",  "x",      "y",      "z",        "qw",  "qx",
                                     "qy",  "qz", "boat_x", "boat_y", "boat_yaw", "pan", "tilt"};
  ForEachCsvRow(poses_csv, [&](int line, const std::vector<std::string_view>& f) {
    NeedColumns(poses_path, line, f, 14);
    double v[14];
    for (size_t i = 0; i < 14; ++i) v[i] = Number(poses_path, line, f, i, kPoseNames[i]);
    if (v[0] < 0 || v[0] > 1e9 || v[0] != std::floor(v[0]))  // 1e129 overflowed the cast
      throw Error(StringPrintf("%s:%d: column 1 (seq) is not an image number: %g",
                               poses_path.c_str(), line, v[0]));
    const Eigen::Quaterniond q(v[5], v[6], v[7], v[8]);
    if (std::abs(q.norm() - 1.0) > 1e-3)
      throw Error(StringPrintf("%s:%d: quaternion (qw,qx,qy,qz) is not unit (norm %.6f)",
                               poses_path.c_str(), line, q.norm()));
    TruthPose p;
    p.seq = static_cast<seq_t>(v[0]);
    p.t = v[1];
    p.world_from_camera = Rigid3d(q, Eigen::Vector3d(v[2], v[3], v[4]));
    p.boat_x = v[9];
    p.boat_y = v[10];
    p.boat_yaw = v[11];
    p.pan = v[12];
    p.tilt = v[13];
    truth.poses.push_back(p);
  });
  if (truth.poses.empty()) throw Error(poses_path + ": no data rows");

  const std::string scene_path = JoinPath(dir, "scene.txt");
  if (scene_txt) {
    ForEachLine(*scene_txt, [&](std::string_view raw, int line_number) {
      const std::string_view line = Trim(raw);
      if (line.empty() || line.front() == '#') return;
      const size_t space = line.find(' ');
      if (space == std::string_view::npos)
        throw Error(StringPrintf("%s:%d: expected 'key value'", scene_path.c_str(), line_number));
      const std::string key(line.substr(0, space));
      const std::string_view value = Trim(line.substr(space + 1));
      auto number = [&]() {
        const auto v = ParseDouble(value);
        if (!v || !std::isfinite(*v))
          throw Error(StringPrintf("%s:%d: %s is not a number: '%.*s'", scene_path.c_str(),
                                   line_number, key.c_str(), static_cast<int>(value.size()),
                                   value.data()));
        return *v;
      };
      if (key == "seed") {
        const auto v = ParseInteger(value);
        if (!v || *v < 0)
          throw Error(StringPrintf("%s:%d: seed is not a non-negative integer", scene_path.c_str(),
                                   line_number));
        truth.seed = static_cast<uint64_t>(*v);
      } else if (key == "date") {
        truth.date = std::string(value);
      } else if (key == "start_hour") {
        truth.start_hour = number();
      } else if (key == "overcast") {
        truth.overcast = number();
      } else if (key == "water_level_z") {
        truth.water_level_z = number();
      } else if (key == "image_scale") {
        truth.image_scale = number();
        if (truth.image_scale <= 0 || truth.image_scale > 1)
          throw Error(StringPrintf("%s:%d: image_scale must be in (0, 1]", scene_path.c_str(),
                                   line_number));
      }  // unknown keys are ignored: later versions may add some
    });
  }

  const std::string changes_path = JoinPath(dir, "changes.csv");
  if (changes_csv) {
    static const char* kNames[] = {"id", "kind", "x", "y", "z", "radius", "day", "in_effect"};
    ForEachCsvRow(*changes_csv, [&](int line, const std::vector<std::string_view>& f) {
      NeedColumns(changes_path, line, f, 8);
      TruthChange c;
      const double id = Number(changes_path, line, f, 0, kNames[0]);
      const double day = Number(changes_path, line, f, 6, kNames[6]);
      if (std::abs(id) > 1e9 || std::abs(day) > 1e9)  // beyond int / long: not a change row
        throw Error(StringPrintf("%s:%d: id or day out of range", changes_path.c_str(), line));
      c.id = static_cast<int>(id);
      c.kind = std::string(f[1]);
      if (c.kind.empty())
        throw Error(StringPrintf("%s:%d: column 2 (kind) is empty", changes_path.c_str(), line));
      c.position = {Number(changes_path, line, f, 2, kNames[2]),
                    Number(changes_path, line, f, 3, kNames[3]),
                    Number(changes_path, line, f, 4, kNames[4])};
      c.radius = Number(changes_path, line, f, 5, kNames[5]);
      c.day = static_cast<long>(day);
      c.in_effect = Number(changes_path, line, f, 7, kNames[7]) != 0;
      truth.changes.push_back(c);
    });
  }
  return truth;
}

std::vector<TruthPoint> LoadTruthPoints(const std::string& survey_dir) {
  const std::string path = JoinPath(TruthDir(survey_dir), "points.csv");
  if (!FileExists(path)) throw Error(path + ": no true points (file missing)");
  return ParseTruthPoints(ReadTextFile(path), path);
}

std::vector<TruthPoint> ParseTruthPoints(std::string_view text, const std::string& path) {
  static const char* kNames[] = {"seq", "u", "v", "x", "y", "z", "depth"};
  std::vector<TruthPoint> points;
  ForEachCsvRow(text, [&](int line, const std::vector<std::string_view>& f) {
    NeedColumns(path, line, f, 7);
    double v[7];
    for (size_t i = 0; i < 7; ++i) v[i] = Number(path, line, f, i, kNames[i]);
    if (v[0] < 0 || v[0] > 1e9)
      throw Error(StringPrintf("%s:%d: column 1 (seq) is not an image number: %g", path.c_str(),
                               line, v[0]));
    TruthPoint p;
    p.seq = static_cast<seq_t>(v[0]);
    p.pixel = {v[1], v[2]};
    p.point_in_world = {v[3], v[4], v[5]};
    p.depth = v[6];
    points.push_back(p);
  });
  return points;
}

void WriteSurveyTruth(const std::string& survey_dir, const SurveyTruth& truth) {
  const std::string dir = TruthDir(survey_dir);
  CreateDirectories(dir);
  std::string out = std::string(kPosesHeader) + "\n";
  out.reserve(truth.poses.size() * 200);
  for (const TruthPose& p : truth.poses) {
    const Eigen::Quaterniond& q = p.world_from_camera.rotation;
    const Eigen::Vector3d& t = p.world_from_camera.translation;
    out += StringPrintf("%lld,%.6f,%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f,%.6f,%.6f,%.9f,%.9f,%.9f\n",
                        static_cast<long long>(p.seq), p.t, t.x(), t.y(), t.z(), q.w(), q.x(),
                        q.y(), q.z(), p.boat_x, p.boat_y, p.boat_yaw, p.pan, p.tilt);
  }
  WriteTextFile(JoinPath(dir, "poses.csv"), out);

  out = "# Rivage simulated survey: what rebuilds its world (docs/data-formats.md)\n";
  out += StringPrintf("seed %llu\n", static_cast<unsigned long long>(truth.seed));
  out += "date " + truth.date + "\n";
  out += StringPrintf("start_hour %.6f\n", truth.start_hour);
  out += StringPrintf("overcast %.6f\n", truth.overcast);
  out += StringPrintf("water_level_z %.6f\n", truth.water_level_z);
  out += StringPrintf("image_scale %.6f\n", truth.image_scale);
  WriteTextFile(JoinPath(dir, "scene.txt"), out);

  out = std::string(kChangesHeader) + "\n";
  for (const TruthChange& c : truth.changes) {
    out += StringPrintf("%d,%s,%.3f,%.3f,%.3f,%.3f,%ld,%d\n", c.id, c.kind.c_str(), c.position.x(),
                        c.position.y(), c.position.z(), c.radius, c.day, c.in_effect ? 1 : 0);
  }
  WriteTextFile(JoinPath(dir, "changes.csv"), out);
}

void WriteTruthPoints(const std::string& survey_dir, const std::vector<TruthPoint>& points) {
  const std::string dir = TruthDir(survey_dir);
  CreateDirectories(dir);
  std::string out = std::string(kPointsHeader) + "\n";
  out.reserve(points.size() * 64);
  for (const TruthPoint& p : points) {
    out += StringPrintf("%lld,%.1f,%.1f,%.4f,%.4f,%.4f,%.4f\n", static_cast<long long>(p.seq),
                        p.pixel.x(), p.pixel.y(), p.point_in_world.x(), p.point_in_world.y(),
                        p.point_in_world.z(), p.depth);
  }
  WriteTextFile(JoinPath(dir, "points.csv"), out);
}

}  // namespace rivage
