#include "core/labels/label.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::labels {

const char* AlignmentQualityName(AlignmentQuality quality) {
  switch (quality) {
    case AlignmentQuality::kPrecise:
      return "precise";
    case AlignmentQuality::kCoarse:
      return "coarse";
    case AlignmentQuality::kMisaligned:
      return "misaligned";
  }
  return "?";
}

std::optional<AlignmentQuality> ParseAlignmentQuality(std::string_view text) {
  for (AlignmentQuality q :
       {AlignmentQuality::kPrecise, AlignmentQuality::kCoarse, AlignmentQuality::kMisaligned}) {
    if (text == AlignmentQualityName(q)) return q;
  }
  return std::nullopt;
}

const char* LabelKindName(LabelKind kind) {
  switch (kind) {
    case LabelKind::kQuality:
      return "quality";
    case LabelKind::kCoarseTruth:
      return "coarse_truth";
    case LabelKind::kCorrespondence:
      return "correspondence";
  }
  return "?";
}

std::optional<LabelKind> ParseLabelKind(std::string_view text) {
  for (LabelKind k : {LabelKind::kQuality, LabelKind::kCoarseTruth, LabelKind::kCorrespondence}) {
    if (text == LabelKindName(k)) return k;
  }
  return std::nullopt;
}

bool Label::operator==(const Label& o) const {
  return id == o.id && kind == o.kind && comparison == o.comparison && pair == o.pair &&
         a_survey == o.a_survey && b_survey == o.b_survey && a_seq == o.a_seq && b_seq == o.b_seq &&
         value == o.value && points == o.points && a_width == o.a_width && a_height == o.a_height &&
         b_width == o.b_width && b_height == o.b_height && start_b_seq == o.start_b_seq &&
         seconds == o.seconds && author == o.author && created_at == o.created_at;
}

LabelKey KeyOf(const Label& label) {
  // A coarse-truth label is about a reference frame against a target survey; the others are
  // about a pair of a comparison.
  if (label.kind == LabelKind::kCoarseTruth) {
    return {static_cast<int>(label.kind), 0, -1, label.a_survey, label.a_seq, label.b_survey};
  }
  return {static_cast<int>(label.kind), label.comparison, label.pair, "", -1, ""};
}

void ValidateLabel(const Label& label) {
  const std::string what = std::string("label (") + LabelKindName(label.kind) + ")";
  const bool cleared = label.value == kLabelCleared;
  switch (label.kind) {
    case LabelKind::kQuality:
      if (!cleared && !ParseAlignmentQuality(label.value)) {
        throw Error(what + ": value '" + label.value +
                    "' is not precise, coarse, misaligned or cleared");
      }
      break;
    case LabelKind::kCoarseTruth:
      if (!cleared && label.value != "confirmed") {
        throw Error(what + ": value '" + label.value + "' is not confirmed or cleared");
      }
      if (label.a_survey.empty() || label.b_survey.empty() || label.a_seq < 0) {
        throw Error(what + ": a_survey, a_seq and b_survey are required");
      }
      if (!cleared && label.b_seq < 0) throw Error(what + ": b_seq is required");
      break;
    case LabelKind::kCorrespondence:
      if (!cleared && label.value != "matched" && label.value != "failed") {
        throw Error(what + ": value '" + label.value + "' is not matched, failed or cleared");
      }
      if (label.value == "matched" && label.points.empty()) {
        throw Error(what + ": a matched correspondence needs at least one point");
      }
      for (const PointMatch& p : label.points) {
        const bool inside = p.a_x >= 0 && p.a_y >= 0 && p.b_x >= 0 && p.b_y >= 0 &&
                            p.a_x <= label.a_width && p.a_y <= label.a_height &&
                            p.b_x <= label.b_width && p.b_y <= label.b_height;
        if (!inside) {
          throw Error(what + StringPrintf(": point (%g, %g) -> (%g, %g) outside the images "
                                          "(%dx%d, %dx%d)",
                                          p.a_x, p.a_y, p.b_x, p.b_y, label.a_width, label.a_height,
                                          label.b_width, label.b_height));
        }
      }
      break;
  }
  if (label.kind != LabelKind::kCoarseTruth && (label.comparison <= 0 || label.pair < 0)) {
    throw Error(what + ": comparison and pair are required");
  }
  if (!(label.seconds >= 0) || !std::isfinite(label.seconds)) {
    throw Error(what + StringPrintf(": seconds %g is not a time", label.seconds));
  }
}

std::vector<Label> LatestLabels(const std::vector<Label>& history) {
  std::vector<size_t> order(history.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t x, size_t y) { return history[x].id < history[y].id; });
  std::map<LabelKey, size_t> latest;  // key -> rank in `order`
  for (size_t r = 0; r < order.size(); ++r) latest[KeyOf(history[order[r]])] = r;
  std::vector<size_t> ranks;
  for (const auto& [key, r] : latest) {
    if (history[order[r]].value != kLabelCleared) ranks.push_back(r);
  }
  // Back into history order, so the output does not depend on the key's sort.
  std::sort(ranks.begin(), ranks.end());
  std::vector<Label> out;
  out.reserve(ranks.size());
  for (size_t r : ranks) out.push_back(history[order[r]]);
  return out;
}

QualityCounts CountQualities(const std::vector<Label>& latest, int64_t comparison) {
  QualityCounts counts;
  for (const Label& l : latest) {
    if (l.kind != LabelKind::kQuality || l.comparison != comparison) continue;
    const auto q = ParseAlignmentQuality(l.value);
    if (!q) continue;
    if (*q == AlignmentQuality::kPrecise) ++counts.precise;
    if (*q == AlignmentQuality::kCoarse) ++counts.coarse;
    if (*q == AlignmentQuality::kMisaligned) ++counts.misaligned;
  }
  return counts;
}

void LabelTimeOptions::Check() const {
  RIVAGE_CHECK(truncate_s > 0, "LabelTimeOptions.truncate_s must be positive");
}

std::vector<double> StudyTimes(const std::vector<Label>& labels, LabelKind kind,
                               const LabelTimeOptions& options, int* interrupted) {
  options.Check();
  std::vector<double> times;
  int dropped = 0;
  for (const Label& l : labels) {
    if (l.kind != kind || l.value == kLabelCleared) continue;
    if (l.seconds > options.truncate_s) {
      ++dropped;
    } else {
      times.push_back(l.seconds);
    }
  }
  if (interrupted != nullptr) *interrupted = dropped;
  return times;
}

std::vector<double> StudyDisplacements(const std::vector<Label>& latest) {
  std::vector<double> out;
  for (const Label& l : latest) {
    if (l.kind != LabelKind::kCorrespondence || l.value != "matched") continue;
    const double sx =
        l.b_width > 0 && l.a_width > 0 ? static_cast<double>(l.a_width) / l.b_width : 1;
    const double sy =
        l.b_height > 0 && l.a_height > 0 ? static_cast<double>(l.a_height) / l.b_height : 1;
    for (const PointMatch& m : l.points)
      out.push_back(std::hypot(m.b_x * sx - m.a_x, m.b_y * sy - m.a_y));
  }
  return out;
}

std::string NowIso8601() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const int ms = static_cast<int>(
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
  std::tm tm{};
  gmtime_r(&t, &tm);
  return StringPrintf("%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900, tm.tm_mon + 1,
                      tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
}

}  // namespace rivage::labels
