#include "core/align/pose_align.h"

#include <cmath>
#include <unordered_map>

#include "core/align/frame_sampling.h"
#include "core/geometry/symphony_pose.h"
#include "core/slam/slam_result_reader.h"
#include "core/util/file.h"

namespace rivage::align {
namespace {

struct PoseFrame {
  PlacedFrame frame;
  Eigen::Vector2d shore = Eigen::Vector2d::Zero();  // centroid of the shore points seen
  bool has_shore = false;
};

std::vector<PoseFrame> GpsFrames(const Survey& survey, double step_s) {
  std::vector<PoseFrame> out;
  for (const PlacedFrame& f : SampleFrames(survey, step_s, false)) out.push_back({f});
  return out;
}

// SLAM's poses joined with the survey's frames (for pan and tilt) by seq.
std::vector<PoseFrame> SlamFrames(const Survey& survey, double step_s, const AlignOptions& options,
                                  Feedback* feedback) {
  const std::string dir = slam::SlamDirOf(survey.root);
  if (!slam::HasSlamMap(dir) && options.run_slam) options.run_slam(survey.root, feedback);
  if (!slam::HasSlamMap(dir)) {
    throw Error("survey " + survey.id + ": no SLAM results in " + dir + " (run `rivage-cli slam " +
                survey.root + " --out " + dir + "` first)");
  }
  const slam::SlamMap map = slam::ReadSlamMap(dir);
  std::unordered_map<int64_t, Eigen::Vector2d> shore;
  for (const slam::SlamLandmarkRow& l : map.landmarks)
    if (l.cls == LandmarkClass::kShore) shore[l.id] = l.point.head<2>();
  std::map<seq_t, std::vector<int64_t>> seen;
  if (FileExists(JoinPath(dir, "tracks.csv"))) seen = slam::ReadSlamObservations(dir);
  std::unordered_map<seq_t, size_t> index;
  for (size_t k = 0; k < survey.frames.size(); ++k) index[survey.frames[k].seq] = k;

  std::vector<PoseFrame> out;
  double last = -INFINITY;
  for (const slam::SlamPoseRow& p : map.poses) {
    const auto it = index.find(p.seq);
    if (it == index.end()) {
      throw Error(dir + "/poses.csv: seq " + std::to_string(p.seq) + " is not a frame of survey " +
                  survey.id + " (SLAM of another survey?)");
    }
    const Frame& f = survey.frames[it->second];
    if (!UsableForAlignment(f) || p.t < last + step_s) continue;
    last = p.t;
    PoseFrame pf;
    const Eigen::Vector3d view = SymphonyViewDirection(p.yaw, f.pan, f.tilt);
    pf.frame = {it->second, p.seq, p.t, p.position.head<2>(), std::atan2(view.y(), view.x())};
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    if (const auto s = seen.find(p.seq); s != seen.end()) {
      for (int64_t id : s->second) {
        const auto l = shore.find(id);
        if (l == shore.end()) continue;
        sum += l->second;
        ++n;
      }
    }
    if (n > 0) {
      pf.shore = sum / n;
      pf.has_shore = true;
    }
    out.push_back(pf);
  }
  if (out.empty()) throw Error(dir + "/poses.csv: no usable SLAM pose of survey " + survey.id);
  return out;
}

}  // namespace

void AlignByPose(const Survey& a, const Survey& b, const AlignOptions& options, Feedback* feedback,
                 AlignResult* result) {
  const bool slam = options.method == AlignMethod::kSlam;
  const std::vector<PoseFrame> fa =
      slam ? SlamFrames(a, options.step_s, options, feedback) : GpsFrames(a, options.step_s);
  const std::vector<PoseFrame> fb = slam ? SlamFrames(b, options.pose_b_step_s, options, feedback)
                                         : GpsFrames(b, options.pose_b_step_s);
  if (fa.empty()) throw Error("survey " + a.id + ": no usable frame to align");
  if (fb.empty()) throw Error("survey " + b.id + ": no usable frame to align");
  if (feedback) feedback->ThrowIfCancelled();

  CostMatrix& m = result->matrix;
  for (const PoseFrame& f : fa) m.a_seqs.push_back(f.frame.seq), m.a_times.push_back(f.frame.t);
  for (const PoseFrame& f : fb) m.b_seqs.push_back(f.frame.seq), m.b_times.push_back(f.frame.t);
  m.Resize(fa.size(), fb.size());
  const double window_rad = options.window_deg * M_PI / 180.0;
  for (size_t i = 0; i < fa.size(); ++i) {
    int best = -1;
    double best_d = INFINITY, best_distance = 0;
    for (size_t j = 0; j < fb.size(); ++j) {
      if (!InWindow(fa[i].frame, fb[j].frame, options.window_m, window_rad)) continue;
      ++result->stats.pairs_scored;
      const double distance = (fa[i].frame.position - fb[j].frame.position).norm();
      double d = distance;
      if (slam && fa[i].has_shore && fb[j].has_shore)
        d += options.slam_shore_weight * (fa[i].shore - fb[j].shore).norm();
      m.at(i, j) = static_cast<float>(d);
      if (d < best_d) best_d = d, best = static_cast<int>(j), best_distance = distance;
    }
    if (best >= 0 && best_distance <= options.pose_max_distance_m) {
      result->path.push_back({static_cast<int>(i), best});
      result->alignment.matches.push_back({fa[i].frame.seq, fb[best].frame.seq, best_d});
    }
    if (feedback && (i & 31) == 0) {
      feedback->ThrowIfCancelled();
      feedback->SetProgress(static_cast<double>(i + 1) / fa.size(), "pose distances");
    }
  }
}

}  // namespace rivage::align
