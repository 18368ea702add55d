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
//
// change_eval --project P.rivage [--comparison C ...] [--top K]: the same measure on the
// comparisons stored in a project (by `rivage-cli compare`: its pairs, registrations and
// consistency), with the candidates the `changes` command computes, one row per comparison.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/changes/change_candidates.h"
#include "core/export/project_export.h"
#include "core/flow/flow_tools.h"
#include "core/flow/shore_mask.h"
#include "core/flow/sift_flow.h"
#include "core/project/project.h"
#include "core/sim/truth_io.h"
#include "core/survey/survey_loader.h"
#include "core/util/error.h"
#include "core/util/image_io.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage {
namespace {

using changes::ChangeCandidate;
using changes::ChangeCandidateOptions;
using changes::PlaceOfPixel;
using changes::RankCandidates;
using changes::SuggestChanges;
using exports::ComputeComparisonChanges;
using flow::ComputeSiftFlow;
using flow::ShoreMaskFromLandmarks;
using flow::ShoreMaskOptions;
using flow::SiftFlowOptions;
using flow::SiftFlowResult;
using flow::WarpByFlow;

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
  ChangeCandidateOptions options;
};

bool Hits(const ChangeCandidate& c, const cv::Vec3d& disc) {
  const double pad = disc[2] + 8.0;
  const cv::Rect r = c.bbox;
  const double dx = std::max({r.x - disc[0], 0.0, disc[0] - (r.x + r.width)});
  const double dy = std::max({r.y - disc[1], 0.0, disc[1] - (r.y + r.height)});
  return dx * dx + dy * dy <= pad * pad;
}

// The planted changes a frame sees: id -> disc (centre px, radius px). A change is seen when
// its centre projects into the image, 1-60 m ahead, in front of the surfaces the frame sees
// there (the true surface point nearest the pixel is not much closer). `projected` counts
// the frames each change projects into, hidden or not.
std::map<int, cv::Vec3d> ChangesInView(const std::vector<TruthChange>& differing,
                                       const Rigid3d& world_from_camera, const CameraModel& camera,
                                       const std::vector<Eigen::Vector3d>& points,
                                       std::map<int, int>* projected) {
  std::map<int, cv::Vec3d> out;
  const Rigid3d camera_from_world = world_from_camera.Inverse();
  for (const TruthChange& c : differing) {
    const Eigen::Vector3d pc = camera_from_world * c.position;
    Eigen::Vector2d uv;
    if (pc.z() < 1.0 || pc.z() > 60.0 || !camera.Project(pc, &uv) || !camera.InImage(uv, 4)) {
      continue;
    }
    double nearest_px = 1e9, nearest_depth = 0;
    for (const Eigen::Vector3d& q : points) {
      const Eigen::Vector3d qc = camera_from_world * q;
      Eigen::Vector2d quv;
      if (qc.z() > 0 && camera.Project(qc, &quv) && (quv - uv).norm() < nearest_px) {
        nearest_px = (quv - uv).norm();
        nearest_depth = qc.z();
      }
    }
    ++(*projected)[c.id];
    if (nearest_px < 20 && nearest_depth < pc.z() - c.radius - 1.5) continue;  // hidden
    out[c.id] = cv::Vec3d(uv.x(), uv.y(), camera.fx * c.radius / pc.z());
  }
  return out;
}

std::vector<TruthChange> Differing(const SurveyTruth& ta, const SurveyTruth& tb) {
  std::vector<TruthChange> differing;
  for (size_t i = 0; i < ta.changes.size() && i < tb.changes.size(); ++i) {
    if (ta.changes[i].in_effect != tb.changes[i].in_effect) differing.push_back(ta.changes[i]);
  }
  return differing;
}

// Top-K recall and precision of ranked candidates against the changes each pair sees.
struct Score {
  int in_view = 0, found = 0, hits = 0, ranked = 0;
};
Score ScoreRanked(const std::vector<ChangeCandidate>& ranked,
                  const std::map<int, std::map<int, cv::Vec3d>>& seen_by_pair) {
  Score score;
  std::map<int, bool> in_view, found;
  for (const auto& [pair, changes] : seen_by_pair)
    for (const auto& [id, disc] : changes) in_view[id] = true;
  for (const ChangeCandidate& c : ranked) {
    bool hit = false;
    const auto it = seen_by_pair.find(c.pair);
    if (it != seen_by_pair.end()) {
      for (const auto& [id, disc] : it->second) {
        if (Hits(c, disc)) hit = found[id] = true;
      }
    }
    score.hits += hit;
  }
  score.in_view = static_cast<int>(in_view.size());
  score.found = static_cast<int>(found.size());
  score.ranked = static_cast<int>(ranked.size());
  return score;
}

int ProjectMain(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: change_eval --project P.rivage [--comparison C ...] [--top K]\n");
    return 2;
  }
  std::vector<int64_t> ids;
  int top = 10;
  for (int i = 3; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--comparison") ids.push_back(std::atoll(argv[i + 1]));
    if (std::string(argv[i]) == "--top") top = std::atoi(argv[i + 1]);
  }
  project::Project project = project::Project::Open(argv[2], project::OpenMode::kReadOnly);
  if (ids.empty()) {
    for (const project::ComparisonRecord& c : project.Comparisons()) ids.push_back(c.id);
  }
  std::printf(
      "| comparison | pairs | changes differing / in view (pairs seeing them) | candidates | "
      "recall in top %d | precision of top %d | time |\n| --- | --- | --- | --- | --- | --- | --- "
      "|\n",
      top, top);
  Score total;
  for (const int64_t id : ids) {
    const auto c = project.FindComparison(id);
    if (!c) throw Error(StringPrintf("no comparison %lld", static_cast<long long>(id)));
    const std::string root_a = project.FindSurvey(c->a)->root;
    const std::string root_b = project.FindSurvey(c->b)->root;
    ImportReport report;
    const Survey a = LoadSurvey(root_a, &report);
    const SurveyTruth ta = LoadSurveyTruth(root_a), tb = LoadSurveyTruth(root_b);
    std::map<seq_t, std::vector<Eigen::Vector3d>> points_by_seq;
    for (const TruthPoint& p : LoadTruthPoints(root_a))
      points_by_seq[p.seq].push_back(p.point_in_world);
    const std::vector<TruthChange> differing = Differing(ta, tb);
    std::map<int, std::map<int, cv::Vec3d>> seen_by_pair;
    std::map<int, int> projected, pairs_seeing;
    const std::vector<project::PairRecord> pairs = project.Pairs(id);
    for (const project::PairRecord& pair : pairs) {
      const int pose = ta.FindSeq(pair.a_seq);
      if (pose < 0) continue;
      const auto seen = ChangesInView(differing, ta.poses[pose].world_from_camera, a.camera,
                                      points_by_seq[pair.a_seq], &projected);
      if (seen.empty()) continue;
      seen_by_pair[pair.index] = seen;
      for (const auto& [change, disc] : seen) ++pairs_seeing[change];
    }
    Timer timer;
    std::vector<ChangeCandidate> ranked = ComputeComparisonChanges(project, id, {});
    const size_t count = ranked.size();
    if (static_cast<int>(ranked.size()) > top) ranked.resize(top);
    const Score score = ScoreRanked(ranked, seen_by_pair);
    std::string seen_text;
    for (const auto& [change, n] : pairs_seeing)
      seen_text += StringPrintf("%s%d: %d", seen_text.empty() ? "" : ", ", change, n);
    std::printf("| %lld %s→%s | %zu | %zu / %d (%s) | %zu | %d / %d | %d / %d | %.0f s |\n",
                static_cast<long long>(id), c->a.c_str(), c->b.c_str(), pairs.size(),
                differing.size(), score.in_view, seen_text.c_str(), count, score.found,
                score.in_view, score.hits, score.ranked, timer.ElapsedSeconds());
    std::fflush(stdout);
    total.in_view += score.in_view;
    total.found += score.found;
    total.hits += score.hits;
    total.ranked += score.ranked;
  }
  std::printf("| all | | %d in view | | %d / %d | %d / %d | |\n", total.in_view, total.found,
              total.in_view, total.hits, total.ranked);
  return 0;
}

int Main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--project") return ProjectMain(argc, argv);
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: change_eval A_DIR B_DIR [--step N] [--top K]\n"
                 "       change_eval --project P.rivage [--comparison C ...] [--top K]\n");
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

  const std::vector<TruthChange> differing = Differing(ta, tb);
  std::printf("changes differing between %s and %s: %zu\n", a.id.c_str(), b.id.c_str(),
              differing.size());

  std::vector<EvalPair> pairs;
  std::map<int, int> projected;  // change id -> pairs whose A image it projects into
  Timer timer;
  SiftFlowOptions flow_options;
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
    ShoreMaskOptions mask_options;
    mask_options.disc_radius_px = 28.0 * camera.width / 704.0;
    mask_options.landmarks.water_below_z = ta.water_level_z;
    p.mask = ShoreMaskFromLandmarks(p.points, {}, p.world_from_camera, camera, mask_options);
    const SiftFlowResult flow = ComputeSiftFlow(p.reference, target, p.mask, flow_options);
    p.warped = WarpByFlow(target, flow.flow);
    p.consistency = flow.consistency;
    p.changes = ChangesInView(differing, p.world_from_camera, camera, p.points, &projected);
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
    Row row{name, ChangeCandidateOptions()};
    edit(row.options);
    return row;
  };
  const std::vector<Row> rows = {
      variant("shore mask gate (SuggestChanges defaults)", [](ChangeCandidateOptions&) {}),
      variant("no consistency gate",
              [](ChangeCandidateOptions& o) { o.min_consistent_fraction = 0; }),
      variant("colour only", [](ChangeCandidateOptions& o) { o.structure_weight = 0; }),
      variant("8 px cells", [](ChangeCandidateOptions& o) { o.cell_px = 8; }),
      variant("32 px cells", [](ChangeCandidateOptions& o) { o.cell_px = 32; }),
      variant("z > 5", [](ChangeCandidateOptions& o) { o.z_threshold = 5; }),
      variant(kNoMask, [](ChangeCandidateOptions&) {})};

  std::printf(
      "| options | candidates | recall of in-view changes in top %d | precision of top %d |\n", top,
      top);
  std::printf("| --- | --- | --- | --- |\n");
  for (const Row& row : rows) {
    std::vector<ChangeCandidate> all;
    for (size_t k = 0; k < pairs.size(); ++k) {
      const EvalPair& p = pairs[k];
      const bool use_mask = row.name != kNoMask;
      for (ChangeCandidate c : SuggestChanges(p.reference, p.warped, p.consistency,
                                              use_mask ? p.mask : cv::Mat(), row.options)) {
        c.pair = static_cast<int>(k);
        const Eigen::Vector2d centre(c.bbox.x + c.bbox.width / 2.0, c.bbox.y + c.bbox.height / 2.0);
        c.place = PlaceOfPixel(centre, p.world_from_camera, camera, p.points);
        all.push_back(c);
      }
    }
    const size_t total = all.size();
    const std::vector<ChangeCandidate> ranked = RankCandidates(all, 3.0, top);
    std::map<int, std::map<int, cv::Vec3d>> seen_by_pair;
    for (size_t k = 0; k < pairs.size(); ++k) seen_by_pair[static_cast<int>(k)] = pairs[k].changes;
    const Score score = ScoreRanked(ranked, seen_by_pair);
    std::printf("| %s | %zu | %d / %zu | %d / %d |\n", row.name.c_str(), total, score.found,
                in_view.size(), score.hits, score.ranked);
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
