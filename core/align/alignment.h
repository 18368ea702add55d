#pragma once

#include <string>
#include <vector>

#include "core/survey/frame.h"

namespace rivage::align {

// One matched frame pair of a coarse alignment (paper §5, eq. 1): for frame a_seq of the
// reference survey A, the frame b_seq of survey B that shows the same place. `score` is the
// method's own measure on that pair (a cost: lower is better, whatever the method; methods
// that maximise a similarity store its negation), so paths and reports compare alike.
struct FrameMatch {
  seq_t a_seq = 0;
  seq_t b_seq = 0;
  double score = 0.0;
};

// The result of every alignment method: the matches, in A's frame order, one per matched
// frame of A (frames of A with no counterpart in B are absent).
struct Alignment {
  std::string method;  // "gps", "slam", "orb", "siftflow", "seqslam", "cnn"
  std::string a_id;    // survey ids (YYMMDD folder names)
  std::string b_id;
  std::vector<FrameMatch> matches;
};

// alignment.csv: the header `a_seq,b_seq,score`, then one row per match (docs/data-formats.md).
// Written whole or not at all (temporary file + rename).
void WriteAlignmentCsv(const std::string& path, const Alignment& alignment);

// Reads an alignment.csv. Extra columns after the first three are ignored; the score column is
// optional (0 when absent), so a labels file `a_seq,b_seq` reads too. Throws rivage::Error
// naming the file and line of a malformed row; an empty result is an error too.
Alignment ReadAlignmentCsv(const std::string& path);

}  // namespace rivage::align
