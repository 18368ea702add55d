#include "core/slam/slam_io.h"

#include <cmath>
#include <sstream>
#include <unordered_map>

#include "core/util/error.h"
#include "core/util/json_writer.h"
#include "core/util/text.h"

namespace rivage::slam {
namespace {

[[noreturn]] void FailAt(const std::string& file_name, int line, const std::string& why) {
  throw Error(StringPrintf("%s:%d: %s", file_name.c_str(), line, why.c_str()));
}

}  // namespace

std::string FormatTracksCsv(const std::vector<SlamFrame>& frames,
                            const std::vector<FeatureTrack>& tracks) {
  std::string out = "track_id,seq,u,v\n";
  for (const FeatureTrack& track : tracks) {
    for (const TrackObservation& obs : track.observations) {
      out +=
          StringPrintf("%lld,%lld,%.3f,%.3f\n", static_cast<long long>(track.id),
                       static_cast<long long>(frames[obs.frame].seq), obs.pixel.x(), obs.pixel.y());
    }
  }
  return out;
}

std::vector<FeatureTrack> ParseTracksCsv(const std::string& text, const std::string& file_name,
                                         const std::vector<SlamFrame>& frames) {
  std::unordered_map<seq_t, int> frame_of;
  for (size_t i = 0; i < frames.size(); ++i) frame_of[frames[i].seq] = static_cast<int>(i);
  std::vector<FeatureTrack> tracks;
  std::unordered_map<track_t, size_t> index_of;
  std::istringstream in(text);
  std::string line;
  std::vector<std::string_view> fields;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string_view trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#' || StartsWith(trimmed, "track_id")) continue;
    SplitFields(trimmed, ',', &fields);
    auto fail = [&](const std::string& why) { FailAt(file_name, line_number, why); };
    if (fields.size() != 4)
      fail(StringPrintf("expected 4 fields (track_id,seq,u,v), found %zu", fields.size()));
    const auto id = ParseInteger(fields[0]);
    const auto seq = ParseInteger(fields[1]);
    const auto u = ParseDouble(fields[2]);
    const auto v = ParseDouble(fields[3]);
    if (!id) FailAt(file_name, line_number, "track_id is not an integer");
    if (!seq) FailAt(file_name, line_number, "seq is not an integer");
    if (!u || !v) FailAt(file_name, line_number, "u and v must be numbers");
    if (!std::isfinite(*u) || !std::isfinite(*v))
      FailAt(file_name, line_number, "u and v must be finite");
    const auto frame = frame_of.find(*seq);
    if (frame == frame_of.end())
      fail(StringPrintf("seq %lld is not a frame this run uses (other --step?)", *seq));
    auto [it, inserted] = index_of.emplace(*id, tracks.size());
    if (inserted) {
      tracks.emplace_back();
      tracks.back().id = *id;
    }
    FeatureTrack& track = tracks[it->second];
    if (!track.observations.empty() && track.observations.back().frame >= frame->second) {
      fail("observations of a track must be in frame order");
    }
    track.observations.push_back({frame->second, Eigen::Vector2d(*u, *v)});
  }
  return tracks;
}

std::string FormatPosesCsv(const SlamResult& result) {
  const SlamGraph& g = result.graph;
  std::string out =
      "seq,t,x,y,z,roll,pitch,yaw,pan,tilt,qw,qx,qy,qz,gps_x,gps_y,compass_yaw,observations,"
      "reproj_before_px,reproj_after_px,vx,vy,wz,imu_yaw_rate\n";
  for (size_t i = 0; i < g.frames.size(); ++i) {
    const SlamFrame& f = g.frames[i];
    const BoatState& s = g.states[i];
    const Eigen::Quaterniond q = WorldFromCamera(s, f.pan, f.tilt).rotation;
    out += StringPrintf(
        "%lld,%.6f,%.4f,%.4f,%.4f,%.6f,%.6f,%.6f,%.6f,%.6f,%.9f,%.9f,%.9f,%.9f,%.4f,%.4f,%.6f,%d,%."
        "3f,%.3f,%.4f,%.4f,%.5f,%.5f\n",
        static_cast<long long>(f.seq), f.t, s.pose[0], s.pose[1], s.pose[2], s.pose[3], s.pose[4],
        WrapAngle(s.pose[5]), f.pan, f.tilt, q.w(), q.x(), q.y(), q.z(), f.gps_x, f.gps_y,
        f.compass_yaw, result.frame_observations[i], result.frame_error_before[i],
        result.frame_error_after[i], s.velocity[0], s.velocity[1], s.velocity[5], f.imu_yaw_rate);
  }
  return out;
}

std::string FormatLandmarksCsv(const SlamResult& result) {
  std::string out = "id,x,y,z,class\n";
  for (const Landmark& l : result.graph.landmarks) {
    if (l.status != LandmarkStatus::kValid) continue;
    out += StringPrintf("%lld,%.4f,%.4f,%.4f,%s\n", static_cast<long long>(l.id), l.point.x(),
                        l.point.y(), l.point.z(), LandmarkClassName(l.cls));
  }
  return out;
}

std::string FormatReprojectionCsv(const SlamResult& result) {
  std::string out = "seq,t,observations,before_px,after_px\n";
  const SlamGraph& g = result.graph;
  for (size_t i = 0; i < g.frames.size(); ++i) {
    out += StringPrintf("%lld,%.6f,%d,%.3f,%.3f\n", static_cast<long long>(g.frames[i].seq),
                        g.frames[i].t, result.frame_observations[i], result.frame_error_before[i],
                        result.frame_error_after[i]);
  }
  return out;
}

std::string FormatSlamReport(const SlamResult& result, const SlamReportContext& c) {
  JsonWriter json;
  json.BeginObject();
  json.Field("survey", c.survey_dir);
  json.Field("rows", c.rows);
  json.Field("step", c.step);
  json.Field("frames_used", static_cast<int>(result.graph.frames.size()));
  json.Field("segments", c.segments);
  json.Key("skipped_rows").BeginObject();
  for (const auto& [reason, count] : c.skipped_rows) json.Field(reason, count);
  json.EndObject();
  json.Field("images_tracked", c.images_tracked);
  json.Field("images_unreadable", c.images_unreadable);
  json.Field("tracks_reused", c.tracks_reused);
  json.Field("tracks", static_cast<int>(result.graph.tracks.size()));
  json.Field("landmarks", result.landmarks_valid);
  json.Key("landmark_classes").BeginObject();
  for (const auto& [name, count] : result.landmark_classes) json.Field(name, count);
  json.EndObject();
  json.Key("landmarks_dropped").BeginObject();
  for (const auto& [reason, count] : result.landmarks_dropped) json.Field(reason, count);
  json.EndObject();
  json.Field("observations", result.observations);
  json.Field("outlier_observations", result.outlier_observations);
  json.Field("reproj_before_px", result.reproj_before_px);
  json.Field("reproj_after_px", result.reproj_after_px);
  json.Field("imu_bias_rad_s", result.graph.imu_bias);
  json.Field("compass_turn_gain_s", result.graph.compass_turn_gain);
  json.Field("windows", result.windows);
  json.Field("solver_iterations", result.solver_iterations);
  json.Field("tracking_s", c.tracking_s);
  json.Field("optimisation_s", result.optimisation_s);
  json.Field("time_s", c.time_s);
  json.Field("peak_rss_mb", c.peak_rss_kb / 1024.0);
  if (c.truth) {
    const TruthMetrics& t = *c.truth;
    json.Field("truth_frames", t.frames);
    json.Field("truth_frames_missing", t.frames_missing);
    json.Field("position_rmse_m", t.position_rmse_m);
    json.Field("position_max_m", t.position_max_m);
    json.Field("heading_rmse_deg", t.heading_rmse_deg);
    json.Field("heading_max_deg", t.heading_max_deg);
    json.Field("gps_rmse_m", t.gps_rmse_m);
    json.Field("compass_rmse_deg", t.compass_rmse_deg);
  }
  json.EndObject();
  return json.str() + "\n";
}

}  // namespace rivage::slam
