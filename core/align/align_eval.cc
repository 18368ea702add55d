#include "core/align/align_eval.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/align/frame_sampling.h"
#include "core/sim/truth_io.h"
#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace rivage::align {
namespace {

struct TruthView {
  seq_t seq;
  Eigen::Vector2d position;
  double yaw;  // optical axis
};

std::vector<TruthView> TruthViews(const std::string& dir) {
  if (!HasSurveyTruth(dir)) throw Error(dir + ": no simulator truth (truth/poses.csv)");
  std::vector<TruthView> out;
  for (const TruthPose& p : LoadSurveyTruth(dir).poses) {
    const Eigen::Vector3d axis = p.world_from_camera.rotation * Eigen::Vector3d::UnitZ();
    out.push_back(
        {p.seq, p.world_from_camera.translation.head<2>(), std::atan2(axis.y(), axis.x())});
  }
  return out;
}

std::unordered_map<seq_t, size_t> IndexBySeq(const Survey& s) {
  std::unordered_map<seq_t, size_t> index;
  for (size_t k = 0; k < s.frames.size(); ++k) index[s.frames[k].seq] = k;
  return index;
}

}  // namespace

Reference SimulatedTruthReference(const std::string& a_dir, const std::string& b_dir,
                                  double max_angle_deg, double max_distance_m) {
  const std::vector<TruthView> a = TruthViews(a_dir), b = TruthViews(b_dir);
  const double max_angle = max_angle_deg * M_PI / 180.0;
  Reference reference;
  for (const TruthView& va : a) {
    double best = INFINITY;
    seq_t best_seq = 0;
    for (const TruthView& vb : b) {
      if (AngleBetween(va.yaw, vb.yaw) >= max_angle) continue;
      const double d = (va.position - vb.position).norm();
      if (d < best) best = d, best_seq = vb.seq;
    }
    if (best <= max_distance_m) reference[va.seq] = best_seq;
  }
  return reference;
}

Reference ReadReferenceLabels(const std::string& path, const Survey& a, const Survey& b) {
  const std::string text = ReadTextFile(path);
  const auto index_a = IndexBySeq(a), index_b = IndexBySeq(b);
  Reference reference;
  std::vector<std::string_view> fields;
  int row = 0;  // OpenSeqSLAM2 matrix rows read
  bool matrix = false, first = true;
  ForEachLine(text, [&](std::string_view line, int number) {
    if (Trim(line).empty() || StartsWith(Trim(line), "#")) return;
    SplitFields(line, ',', &fields);
    const std::string where = StringPrintf("%s:%d: ", path.c_str(), number);
    if (first) {
      first = false;
      if (fields.size() >= 2 && ToLower(fields[0]) == "a_seq") return;  // header
      matrix = fields.size() > 3;
    }
    if (matrix) {
      if (fields.size() != b.frames.size())
        throw Error(where + StringPrintf("a ground-truth matrix row must have one value per "
                                         "image of %s (%zu), not %zu",
                                         b.id.c_str(), b.frames.size(), fields.size()));
      if (row >= static_cast<int>(a.frames.size()))
        throw Error(where + "more ground-truth rows than images of " + a.id);
      double best = 0;
      int best_col = -1;
      for (size_t c = 0; c < fields.size(); ++c) {
        const auto v = ParseDouble(fields[c]);
        if (!v) throw Error(where + "not a number: '" + std::string(fields[c]) + "'");
        if (*v > best) best = *v, best_col = static_cast<int>(c);
      }
      if (best_col >= 0) reference[a.frames[row].seq] = b.frames[best_col].seq;
      ++row;
      return;
    }
    if (fields.size() < 2) throw Error(where + "expected a_seq,b_seq");
    const auto sa = ParseInteger(fields[0]), sb = ParseInteger(fields[1]);
    if (!sa || !sb) throw Error(where + "a_seq and b_seq must be integers");
    if (!index_a.count(*sa))
      throw Error(where + StringPrintf("seq %lld is not a frame of %s", *sa, a.id.c_str()));
    if (!index_b.count(*sb))
      throw Error(where + StringPrintf("seq %lld is not a frame of %s", *sb, b.id.c_str()));
    reference[*sa] = *sb;
  });
  if (reference.empty()) throw Error(path + ": no labelled frame pair");
  return reference;
}

Reference ReferenceFromAlignment(const Alignment& alignment) {
  Reference reference;
  for (const FrameMatch& m : alignment.matches) reference[m.a_seq] = m.b_seq;
  return reference;
}

std::vector<FrameOffset> CompareWithReference(const Alignment& alignment,
                                              const Reference& reference, const Survey& a,
                                              const Survey& b) {
  const auto index_a = IndexBySeq(a), index_b = IndexBySeq(b);
  const auto time_of = [](const Survey& s, const std::unordered_map<seq_t, size_t>& index,
                          seq_t seq) {
    const auto it = index.find(seq);
    if (it == index.end())
      throw Error(StringPrintf("seq %lld is not a frame of survey %s", static_cast<long long>(seq),
                               s.id.c_str()));
    return s.frames[it->second].t;
  };
  const double a0 = a.frames.empty() ? 0.0 : a.frames.front().t;
  std::vector<FrameOffset> out;
  for (const FrameMatch& m : alignment.matches) {
    const auto ref = reference.find(m.a_seq);
    if (ref == reference.end()) continue;
    FrameOffset o;
    o.a_seq = m.a_seq;
    o.a_t = time_of(a, index_a, m.a_seq) - a0;
    o.b_seq = m.b_seq;
    o.reference_b_seq = ref->second;
    o.offset_s = time_of(b, index_b, m.b_seq) - time_of(b, index_b, ref->second);
    out.push_back(o);
  }
  return out;
}

MethodScore Summarise(const std::vector<FrameOffset>& offsets, double step_s) {
  MethodScore s;
  s.frames = static_cast<int>(offsets.size());
  if (offsets.empty()) return s;
  std::vector<double> abs;
  for (const FrameOffset& o : offsets) abs.push_back(std::fabs(o.offset_s));
  std::sort(abs.begin(), abs.end());
  s.median_abs_offset_s = abs[abs.size() / 2];
  double sum = 0;
  int within = 0;
  for (double v : abs) sum += v, within += v <= step_s + 1e-9;
  s.mean_abs_offset_s = sum / abs.size();
  s.within_step = static_cast<double>(within) / abs.size();
  return s;
}

}  // namespace rivage::align
