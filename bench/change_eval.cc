// change_eval A_DIR B_DIR [--step N] [--top K]: recall and precision of the suggested change
// candidates (core/changes) on two simulated surveys, against truth/changes.csv.
//
// The comparison is built as the pipeline would, with truth standing in for what is not
// measured here: every N-th frame of A is paired with the frame of B whose true camera is
// nearest (position, then heading), the pair is registered with SIFT Flow (consistency
// check on), and the shore mask comes from the frame's true surface points (as SLAM's shore
// map would give). A planted change is "in view" of a pair when it differs between the two
// dates and its centre projects into A's image, in front of the surfaces A sees there. A
// candidate hits a change when its box meets the change's projected disc (radius + 8 px).
// Recall: in-view changes hit by the comparison's top K candidates; precision: share of the
// top K that hit a change. Rows for several option sets, as a Markdown table.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/changes/change_candidates.h"
#include "core/flow/flow_tools.h"
#include "core/flow/shore_mask.h"
#include "core/flow/sift_flow.h"
#include "core/sim/truth_io.h"
#include "core/survey/survey_loader.h"
#include "core/util/error.h"
#include "core/util/image_io.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage {
namespace {

struct EvalPair {
  seq_t a_seq = 0, b_seq = 0;
  cv::Mat reference, warped, consistency, mask;
  Rigid3d world_from_camera;
  std::vector<Eigen::Vector3d> points;  // A's true surface points
  // Planted changes this pair sees: id -> disc (centre px, radius px).
  std::map<int, cv::Vec3d> changes;
};

// The `changes` command's default: the same options, cells not gated by the shore mask.
constexpr const char* kNoMask = "no shore mask (the changes command's default)";

struct Row {
  std::string name;
  rivage::changes::ChangeCandidateOptions options;
};

bool Hits(const rivage::changes::ChangeCandidate& c, const cv::Vec3d& disc) {
  const double pad = disc[2] + 8.0;
  const cv::Rect r = c.bbox;
  const double dx = std::max({r.x - disc[0], 0.0, disc[0] - (r.x + r.width)});
  const double dy = std::max({r.y - disc[1], 0.0, disc[1] - (r.y + r.height)});
  return dx * dx + dy * dy <= pad * pad;
}

int Main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: change_eval A_DIR B_DIR [--step N] [--top K]\n");
    return 2;
  }
  int step = 5, top = 10;
  for (int i = 3; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--step") step = std::atoi(argv[i + 1]);
    if (std::string(argv[i]) == "--top") top = std::atoi(argv[i + 1]);
  }
  ImportReport report_a, report_b;
  const Survey a = LoadSurvey(argv[1], &report_a), b = LoadSurvey(argv[2], &report_b);
  const SurveyTruth ta = LoadSurveyTruth(argv[1]), tb = LoadSurveyTruth(argv[2]);
  const std::vector<TruthPoint> points_a = LoadTruthPoints(argv[1]);
  std::map<seq_t, std::vector<Eigen::Vector3d>> points_by_seq;
  for (const TruthPoint& p : points_a) points_by_seq[p.seq].push_back(p.point_in_world);
  const CameraModel camera = a.camera;

  std::vector<TruthChange> differing;
  for (size_t i = 0; i < ta.changes.size() && i < tb.changes.size(); ++i) {
    if (ta.changes[i].in_effect != tb.changes[i].in_effect) differing.push_back(ta.changes[i]);
  }
  std::printf("changes differing between %s and %s: %zu\n", a.id.c_str(), b.id.c_str(),
              differing.size());

  std::vector<EvalPair> pairs;
  std::map<int, int> projected;  // change id -> pairs whose A image it projects into
  Timer timer;
  rivage::flow::SiftFlowOptions flow_options;
  for (size_t i = 0; i < ta.poses.size(); i += step) {
    const TruthPose& pa = ta.poses[i];
    const Eigen::Vector3d axis_a = pa.world_from_camera.rotation * Eigen::Vector3d::UnitZ();
    int best = -1;
    double best_cost = 1e18;
    for (size_t j = 0; j < tb.poses.size(); ++j) {
      const TruthPose& pb = tb.poses[j];
      const Eigen::Vector3d axis_b = pb.world_from_camera.rotation * Eigen::Vector3d::UnitZ();
      if (axis_a.dot(axis_b) < 0.9) continue;
      const double cost =
          (pa.world_from_camera.translation - pb.world_from_camera.translation).norm();
      if (cost < best_cost) best_cost = cost, best = static_cast<int>(j);
    }
    if (best < 0 || best_cost > 3.0) continue;
    const Frame* fa = nullptr;
    const Frame* fb = nullptr;
    for (const Frame& f : a.frames)
      if (f.seq == pa.seq) fa = &f;
    for (const Frame& f : b.frames)
      if (f.seq == tb.poses[best].seq) fb = &f;
    if (fa == nullptr || fb == nullptr || !fa->has_image() || !fb->has_image()) continue;
    EvalPair p;
    p.a_seq = pa.seq;
    p.b_seq = fb->seq;
    p.reference = ReadImage(a.ImagePath(*fa));
    const cv::Mat target = ReadImage(b.ImagePath(*fb));
    p.world_from_camera = pa.world_from_camera;
    p.points = points_by_seq[pa.seq];
    rivage::flow::ShoreMaskOptions mask_options;
    mask_options.disc_radius_px = 28.0 * camera.width / 704.0;
    mask_options.landmarks.water_below_z = ta.water_level_z;
    p.mask = rivage::flow::ShoreMaskFromLandmarks(p.points, {}, p.world_from_camera, camera,
                                                  mask_options);
    const rivage::flow::SiftFlowResult flow =
        rivage::flow::ComputeSiftFlow(p.reference, target, p.mask, flow_options);
    p.warped = rivage::flow::WarpByFlow(target, flow.flow);
    p.consistency = flow.consistency;
    const Rigid3d camera_from_world = p.world_from_camera.Inverse();
    for (const TruthChange& c : differing) {
      const Eigen::Vector3d pc = camera_from_world * c.position;
      Eigen::Vector2d uv;
      if (pc.z() < 1.0 || pc.z() > 60.0 || !camera.Project(pc, &uv) || !camera.InImage(uv, 4)) {
        continue;
      }
      // In front of what A sees there: the true surface point nearest the pixel (a 12 px grid
      // at half size) is not much closer than the change.
      double nearest_px = 1e9, nearest_depth = 0;
      for (const Eigen::Vector3d& q : p.points) {
        const Eigen::Vector3d qc = camera_from_world * q;
        Eigen::Vector2d quv;
        if (qc.z() > 0 && camera.Project(qc, &quv) && (quv - uv).norm() < nearest_px) {
          nearest_px = (quv - uv).norm();
          nearest_depth = qc.z();
        }
      }
      const bool hidden = nearest_px < 20 && nearest_depth < pc.z() - c.radius - 1.5;
      std::fprintf(
          stderr,
          "pair %lld: change %d at (%.0f, %.0f) depth %.1f, nearest surface %.1f px: depth %.1f\n",
          static_cast<long long>(pa.seq), c.id, uv.x(), uv.y(), pc.z(), nearest_px, nearest_depth);
      ++projected[c.id];
      if (hidden) continue;
      p.changes[c.id] = cv::Vec3d(uv.x(), uv.y(), camera.fx * c.radius / pc.z());
    }
    pairs.push_back(std::move(p));
  }
  std::printf("%zu pairs registered in %.1f s\n", pairs.size(), timer.ElapsedSeconds());
  for (const auto& [id, n] : projected) std::printf("change %d projects into %d pairs\n", id, n);
  std::map<int, int> in_view;
  for (const EvalPair& p : pairs) {
    for (const auto& [id, disc] : p.changes) ++in_view[id];
  }
  std::printf("changes in view: %zu (", in_view.size());
  for (const auto& [id, n] : in_view) std::printf(" %d:%d pairs", id, n);
  std::printf(" )\n\n");

  // Each row changes one option of the defaults.
  auto variant = [](const char* name, auto&& edit) {
    Row row{name, rivage::changes::ChangeCandidateOptions()};
    edit(row.options);
    return row;
  };
  const std::vector<Row> rows = {
      variant("shore mask gate (SuggestChanges defaults)",
              [](rivage::changes::ChangeCandidateOptions&) {}),
      variant("no consistency gate",
              [](rivage::changes::ChangeCandidateOptions& o) { o.min_consistent_fraction = 0; }),
      variant("colour only",
              [](rivage::changes::ChangeCandidateOptions& o) { o.structure_weight = 0; }),
      variant("8 px cells", [](rivage::changes::ChangeCandidateOptions& o) { o.cell_px = 8; }),
      variant("32 px cells", [](rivage::changes::ChangeCandidateOptions& o) { o.cell_px = 32; }),
      variant("z > 5", [](rivage::changes::ChangeCandidateOptions& o) { o.z_threshold = 5; }),
      variant(kNoMask, [](rivage::changes::ChangeCandidateOptions&) {})};

  std::printf(
      "| options | candidates | recall of in-view changes in top %d | precision of top %d |\n", top,
      top);
  std::printf("| --- | --- | --- | --- |\n");
  for (const Row& row : rows) {
    std::vector<rivage::changes::ChangeCandidate> all;
    for (size_t k = 0; k < pairs.size(); ++k) {
      const EvalPair& p = pairs[k];
      const bool use_mask = row.name != kNoMask;
      for (rivage::changes::ChangeCandidate c : rivage::changes::SuggestChanges(
               p.reference, p.warped, p.consistency, use_mask ? p.mask : cv::Mat(), row.options)) {
        c.pair = static_cast<int>(k);
        const Eigen::Vector2d centre(c.bbox.x + c.bbox.width / 2.0, c.bbox.y + c.bbox.height / 2.0);
        c.place = rivage::changes::PlaceOfPixel(centre, p.world_from_camera, camera, p.points);
        all.push_back(c);
      }
    }
    const size_t total = all.size();
    const std::vector<rivage::changes::ChangeCandidate> ranked =
        rivage::changes::RankCandidates(all, 3.0, top);
    std::map<int, bool> found;
    int hits = 0;
    for (const rivage::changes::ChangeCandidate& c : ranked) {
      bool hit = false;
      for (const auto& [id, disc] : pairs[c.pair].changes) {
        if (Hits(c, disc)) hit = found[id] = true;
      }
      hits += hit;
    }
    std::printf("| %s | %zu | %zu / %zu | %d / %zu |\n", row.name.c_str(), total, found.size(),
                in_view.size(), hits, ranked.size());
  }
  return 0;
}

}  // namespace
}  // namespace rivage

int main(int argc, char** argv) {
  try {
    return rivage::Main(argc, argv);
  } catch (const rivage::Error& e) {
    std::fprintf(stderr, "change_eval: %s\n", e.what());
    return 3;
  }
}
