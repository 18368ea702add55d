#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/align/alignment.h"
#include "core/survey/survey.h"

namespace rivage::align {

// The reference an alignment is scored against: for a frame of A, the frame of B that shows
// the same place.
using Reference = std::map<seq_t, seq_t>;

// Simulated surveys: for each frame of A, the frame of B whose true camera position
// (truth/poses.csv) is nearest among those whose optical axis is within max_angle_deg of A's;
// frames of A farther than max_distance_m from every such frame have no reference (their place
// is not in B). The definition of /work/shared/checks/align_truth.py.
Reference SimulatedTruthReference(const std::string& a_dir, const std::string& b_dir,
                                  double max_angle_deg = 30.0, double max_distance_m = 10.0);

// A labels file: `a_seq,b_seq` CSV (a header line optional, further columns ignored), or
// OpenSeqSLAM2's ground-truth matrix as CSV (one row per image of A in the survey's order, one
// column per image of B, non-zero where they match; the largest value of a row is its match).
// Seqs that are not frames of the surveys are errors naming the file and line.
Reference ReadReferenceLabels(const std::string& path, const Survey& a, const Survey& b);

// An alignment used as the reference (paper Fig. 12: SLAM's, when nothing better exists).
Reference ReferenceFromAlignment(const Alignment& alignment);

struct FrameOffset {
  seq_t a_seq = 0;
  double a_t = 0.0;  // A's time, s since its first frame
  seq_t b_seq = 0;
  seq_t reference_b_seq = 0;
  double offset_s = 0.0;  // time of the chosen frame of B minus that of the reference's
};

struct MethodScore {
  int frames = 0;  // frames of A with both a match and a reference
  double median_abs_offset_s = 0.0;
  double mean_abs_offset_s = 0.0;
  double within_step = 0.0;  // share of frames with |offset| <= step_s
};

// The offset of each matched frame of A that has a reference. Throws rivage::Error when a seq
// is not a frame of its survey.
std::vector<FrameOffset> CompareWithReference(const Alignment& alignment,
                                              const Reference& reference, const Survey& a,
                                              const Survey& b);
MethodScore Summarise(const std::vector<FrameOffset>& offsets, double step_s);

}  // namespace rivage::align
