#pragma once

// Shared by the labelling-session tests (widgets and app): the pairs of a session and the
// latest label of each, as the journal holds them.
#include <string>
#include <vector>

#include "core/labels/label_journal.h"
#include "widgets/labels/labeling_session.h"

namespace rivage::testing {

// `n` pairs of surveys 140616 / 140707 (a_seq 100 + k, b_seq 200 + k).
inline std::vector<LabelingPair> LabelingPairs(int n) {
  std::vector<LabelingPair> pairs;
  for (int i = 0; i < n; ++i) pairs.push_back({i, "140616", "140707", 100 + i, 200 + i});
  return pairs;
}

// The latest label of each of comparison 7's `n` pairs ("-" where none).
inline std::vector<std::string> LatestLabelValues(labels::LabelJournal* journal, int n) {
  std::vector<std::string> out(n, "-");
  for (const labels::Label& l : labels::LatestLabels(journal->Labels(7))) out[l.pair] = l.value;
  return out;
}

}  // namespace rivage::testing
