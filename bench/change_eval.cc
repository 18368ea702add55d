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
// change_eval --project P.rivage [--project Q.rivage ...] [--comparison C ...] [--top 5,10,20]
// [--variant "NAME key=value ..." ...]: the same measure on the comparisons stored in projects
// (by `rivage-cli compare`: its pairs, registrations and consistency), with the candidates the
// `changes` command computes (or variants of its options), one row per comparison
// (bench/change_eval_sim.sh builds such projects with many planted changes in view).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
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

// One comparison of a project with what the truth says about it.
struct EvalComparison {
  std::string project, name;
  int64_t id = 0;
  size_t pairs = 0, differing = 0;
  std::map<int, std::map<int, cv::Vec3d>> seen_by_pair;  // pair index -> change -> disc
  std::map<int, int> pairs_seeing;                       // change -> pairs that see it
};

EvalComparison LoadEvalComparison(project::Project& project, const std::string& label, int64_t id) {
  const auto c = project.FindComparison(id);
  if (!c) throw Error(StringPrintf("no comparison %lld", static_cast<long long>(id)));
  EvalComparison out;
  out.project = project.path();
  out.id = id;
  out.name = StringPrintf("%s%lld %s→%s", label.c_str(), static_cast<long long>(id), c->a.c_str(),
                          c->b.c_str());
  const std::string root_a = project.FindSurvey(c->a)->root;
  const std::string root_b = project.FindSurvey(c->b)->root;
  ImportReport report;
  const Survey a = LoadSurvey(root_a, &report);
  const SurveyTruth ta = LoadSurveyTruth(root_a), tb = LoadSurveyTruth(root_b);
  std::map<seq_t, std::vector<Eigen::Vector3d>> points_by_seq;
  for (const TruthPoint& p : LoadTruthPoints(root_a))
    points_by_seq[p.seq].push_back(p.point_in_world);
  const std::vector<TruthChange> differing = Differing(ta, tb);
  out.differing = differing.size();
  std::map<int, int> projected;
  const std::vector<project::PairRecord> pairs = project.Pairs(id);
  out.pairs = pairs.size();
  for (const project::PairRecord& pair : pairs) {
    const int pose = ta.FindSeq(pair.a_seq);
    if (pose < 0) continue;
    const auto seen = ChangesInView(differing, ta.poses[pose].world_from_camera, a.camera,
                                    points_by_seq[pair.a_seq], &projected);
    if (seen.empty()) continue;
    out.seen_by_pair[pair.index] = seen;
    for (const auto& [change, disc] : seen) ++out.pairs_seeing[change];
  }
  return out;
}

// A named set of options: "NAME key=value ..." with keys window, colour, structure,
// descriptor, z, cell, consistent, per_pair, area, shift, shift_step, excess
// (CandidateOptions), mask 0/1
// and merge (ComparisonChangesOptions); unnamed keys keep the defaults. "first" is the first
// version.
struct Variant {
  std::string name;
  exports::ComparisonChangesOptions options;
};

exports::ComparisonChangesOptions FirstVersion() {
  exports::ComparisonChangesOptions o;
  o.candidates.photometric_window_px = 0;
  o.candidates.colour_weight = 1.0;
  o.candidates.structure_weight = 1.0;
  o.candidates.descriptor_weight = 0.0;
  o.candidates.z_threshold = 3.5;
  o.candidates.cell_px = 16;
  o.candidates.min_consistent_fraction = 0.3;
  o.candidates.area_exponent = 0.0;
  o.candidates.shift_radius_px = 0;
  o.candidates.min_excess = 0;
  o.candidates.max_per_pair = 5;
  o.use_shore_mask = false;
  o.merge_distance_m = 3.0;
  return o;
}

Variant ParseVariant(const std::string& spec) {
  std::vector<std::string_view> words;
  SplitFields(spec, ' ', &words);
  Variant v;
  v.name = std::string(words.at(0));
  if (v.name == "first") v.options = FirstVersion();
  for (size_t i = 1; i < words.size(); ++i) {
    const std::string word(words[i]);
    const size_t eq = word.find('=');
    if (eq == std::string::npos) throw Error("variant '" + spec + "': expected key=value");
    const std::string key = word.substr(0, eq);
    const double value = std::atof(word.c_str() + eq + 1);
    changes::CandidateOptions& c = v.options.candidates;
    if (key == "window")
      c.photometric_window_px = static_cast<int>(value);
    else if (key == "colour")
      c.colour_weight = value;
    else if (key == "structure")
      c.structure_weight = value;
    else if (key == "descriptor")
      c.descriptor_weight = value;
    else if (key == "z")
      c.z_threshold = value;
    else if (key == "cell")
      c.cell_px = static_cast<int>(value);
    else if (key == "consistent")
      c.min_consistent_fraction = value;
    else if (key == "per_pair")
      c.max_per_pair = static_cast<int>(value);
    else if (key == "area")
      c.area_exponent = value;
    else if (key == "shift")
      c.shift_radius_px = static_cast<int>(value);
    else if (key == "shift_step")
      c.shift_step_px = static_cast<int>(value);
    else if (key == "excess")
      c.min_excess = value;
    else if (key == "mask")
      v.options.use_shore_mask = value != 0;
    else if (key == "merge")
      v.options.merge_distance_m = value;
    else
      throw Error("variant '" + spec + "': unknown key " + key);
  }
  v.options.Check();
  return v;
}

// change_eval --project P.rivage [--project Q.rivage ...] [--comparison C ...] [--top 5,10,20]
// [--variant "NAME key=value ..." ...]: per variant, a table of the comparisons (recall of
// the in-view changes among the top K, precision of the top K, for each K) and the total.
int ProjectMain(int argc, char** argv) {
  std::vector<std::string> paths, specs;
  std::vector<int64_t> ids;
  std::vector<int> tops;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--project")
      paths.push_back(argv[i + 1]);
    else if (flag == "--comparison")
      ids.push_back(std::atoll(argv[i + 1]));
    else if (flag == "--variant")
      specs.push_back(argv[i + 1]);
    else if (flag == "--top") {
      std::vector<std::string_view> fields;
      SplitFields(argv[i + 1], ',', &fields);
      for (const std::string_view f : fields) tops.push_back(std::atoi(std::string(f).c_str()));
    } else {
      std::fprintf(stderr, "change_eval: unknown option %s\n", flag.c_str());
      return 2;
    }
  }
  if (paths.empty()) {
    std::fprintf(stderr,
                 "usage: change_eval --project P.rivage [--project ...] [--comparison C ...] "
                 "[--top 5,10,20] [--variant \"NAME key=value ...\" ...]\n");
    return 2;
  }
  if (tops.empty()) tops = {10};
  if (specs.empty()) specs = {"first", "default"};
  std::vector<Variant> variants;
  for (const std::string& spec : specs) variants.push_back(ParseVariant(spec));

  std::vector<std::unique_ptr<project::Project>> projects;
  std::vector<std::pair<project::Project*, EvalComparison>> comparisons;
  for (const std::string& path : paths) {
    projects.push_back(std::make_unique<project::Project>(
        project::Project::Open(path, project::OpenMode::kReadOnly)));
    project::Project& project = *projects.back();
    std::vector<int64_t> these = ids;
    if (these.empty()) {
      for (const project::ComparisonRecord& c : project.Comparisons()) these.push_back(c.id);
    }
    const std::string label =
        paths.size() > 1 ? std::filesystem::path(path).parent_path().filename().string() + " #"
                         : "";
    for (const int64_t id : these)
      comparisons.emplace_back(&project, LoadEvalComparison(project, label, id));
  }
  std::string header =
      "| comparison | pairs | changes differing / in view (pairs seeing them) | candidates |";
  std::string rule = "| --- | --- | --- | --- |";
  for (const int k : tops) {
    header += StringPrintf(" recall top %d | precision top %d |", k, k);
    rule += " --- | --- |";
  }
  std::vector<std::string> summary;
  for (const Variant& variant : variants) {
    std::printf("\nvariant %s\n\n%s\n%s\n", variant.name.c_str(), header.c_str(), rule.c_str());
    std::vector<Score> totals(tops.size());
    int in_view = 0;
    Timer timer;
    for (auto& [project, c] : comparisons) {
      const std::vector<ChangeCandidate> all =
          ComputeComparisonChanges(*project, c.id, variant.options);
      std::string seen_text;
      for (const auto& [change, n] : c.pairs_seeing)
        seen_text += StringPrintf("%s%d: %d", seen_text.empty() ? "" : ", ", change, n);
      std::string row =
          StringPrintf("| %s | %zu | %zu / %zu (%s) | %zu |", c.name.c_str(), c.pairs, c.differing,
                       c.pairs_seeing.size(), seen_text.c_str(), all.size());
      for (size_t t = 0; t < tops.size(); ++t) {
        std::vector<ChangeCandidate> ranked = all;
        if (static_cast<int>(ranked.size()) > tops[t]) ranked.resize(tops[t]);
        const Score score = ScoreRanked(ranked, c.seen_by_pair);
        row += StringPrintf(" %d / %d | %d / %d |", score.found, score.in_view, score.hits,
                            score.ranked);
        totals[t].found += score.found;
        totals[t].hits += score.hits;
        totals[t].ranked += score.ranked;
      }
      in_view += static_cast<int>(c.pairs_seeing.size());
      std::printf("%s\n", row.c_str());
      std::fflush(stdout);
    }
    std::string all_row = StringPrintf("| all | | %d in view | |", in_view);
    std::string summary_row = "| " + variant.name + " |";
    for (const Score& t : totals) {
      all_row += StringPrintf(" **%d / %d** | **%d / %d** |", t.found, in_view, t.hits, t.ranked);
      summary_row += StringPrintf(" %d / %d | %d / %d |", t.found, in_view, t.hits, t.ranked);
    }
    std::printf("%s\n(%.0f s)\n", all_row.c_str(), timer.ElapsedSeconds());
    summary.push_back(summary_row);
  }
  std::string summary_header = "| variant |", summary_rule = "| --- |";
  for (const int k : tops) {
    summary_header += StringPrintf(" recall top %d | precision top %d |", k, k);
    summary_rule += " --- | --- |";
  }
  std::printf("\nall comparisons\n\n%s\n%s\n", summary_header.c_str(), summary_rule.c_str());
  for (const std::string& row : summary) std::printf("%s\n", row.c_str());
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
