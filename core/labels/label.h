#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "core/survey/frame.h"

namespace rivage::labels {

// What a person says about a registered pair (paper §6.4): the flicker shows the same place
// pixel for pixel, roughly, or not at all.
enum class AlignmentQuality { kPrecise, kCoarse, kMisaligned };
const char* AlignmentQualityName(AlignmentQuality quality);  // precise, coarse, misaligned
std::optional<AlignmentQuality> ParseAlignmentQuality(std::string_view text);

enum class LabelKind {
  kQuality,         // value: precise | coarse | misaligned
  kCoarseTruth,     // §5.4: the frame of b_survey that best matches a_seq; value: confirmed
  kCorrespondence,  // §2: the same physical points clicked in both images; value: matched | failed
};
const char* LabelKindName(LabelKind kind);  // quality, coarse_truth, correspondence
std::optional<LabelKind> ParseLabelKind(std::string_view text);

// Value of a label that withdraws the one before it (an undone first label): history stays
// append-only, and the latest label of its target then says "nothing".
inline constexpr const char* kLabelCleared = "cleared";

// One clicked correspondence, in pixels of each image (origin top left, x right, y down).
struct PointMatch {
  double a_x = 0, a_y = 0, b_x = 0, b_y = 0;
  bool operator==(const PointMatch& o) const {
    return a_x == o.a_x && a_y == o.a_y && b_x == o.b_x && b_y == o.b_y;
  }
};

// One entry of the label history: who said what about which target, when, after how long.
// Labels are never edited or deleted; the latest one of a target counts (LatestLabels).
struct Label {
  int64_t id = 0;  // the project's label id (0 before it is stored)
  LabelKind kind = LabelKind::kQuality;
  int64_t comparison = 0;  // comparison id; 0 for a coarse-truth label made outside one
  int pair = -1;           // pair index in the comparison, from 0; -1 when none
  std::string a_survey, b_survey;
  seq_t a_seq = -1, b_seq = -1;
  std::string value;
  std::vector<PointMatch> points;                            // kCorrespondence
  int a_width = 0, a_height = 0, b_width = 0, b_height = 0;  // image sizes of the points
  seq_t start_b_seq = -1;  // kCoarseTruth: where the target started (closest by GPS/compass)
  double seconds = 0;      // time spent on it
  std::string author;
  std::string created_at;  // ISO 8601 UTC, e.g. 2026-12-15T08:07:36.120Z

  bool operator==(const Label& o) const;
};

// The target a label is about: later labels of the same key replace earlier ones.
using LabelKey = std::tuple<int, int64_t, int, std::string, seq_t, std::string>;
LabelKey KeyOf(const Label& label);

// Throws rivage::Error naming the field when the label is not well-formed (value not valid
// for its kind, missing pair or survey, negative time, points outside their image).
void ValidateLabel(const Label& label);

// The latest label of every target, in id order (history order when ids are 0), cleared ones
// left out.
std::vector<Label> LatestLabels(const std::vector<Label>& history);

// Live shares of one comparison's latest quality labels.
struct QualityCounts {
  int precise = 0, coarse = 0, misaligned = 0;
  int total() const { return precise + coarse + misaligned; }
};
QualityCounts CountQualities(const std::vector<Label>& latest, int64_t comparison);

// The paper's treatment of label times (§2): labels that took longer than this were
// interrupted (the person left), and are left out of the time statistics.
struct LabelTimeOptions {
  double truncate_s = 180.0;  // "truncated at three minutes"
  void Check() const;
};
// Times of the labels of `kind` kept for the statistics; *interrupted (optional) counts the
// ones left out.
std::vector<double> StudyTimes(const std::vector<Label>& labels, LabelKind kind,
                               const LabelTimeOptions& options, int* interrupted = nullptr);

// The displacement of every clicked correspondence (|b - a|, pixels, the images taken at one
// size: b's point scaled to a's image when the sizes differ) of the latest correspondence
// labels; the study's histogram of how far the same physical point moves between surveys.
std::vector<double> StudyDisplacements(const std::vector<Label>& latest);

// The current time as ISO 8601 UTC with milliseconds.
std::string NowIso8601();

}  // namespace rivage::labels
