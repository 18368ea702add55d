#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/align/align_options.h"
#include "core/compare/pair_registration.h"
#include "core/cover/view_set.h"
#include "core/project/records.h"

namespace rivage {
class Feedback;
}
namespace rivage::engine {
class Engine;
}
namespace rivage::project {
class Project;
}

namespace rivage::compare {

// The whole comparison of survey B onto survey A (paper §5–6), every step a task of the
// engine and every result stored in the project as soon as it exists:
//   SLAM of each survey that has images and no <survey>/slam/ (options.align.run_slam)
//   → coarse alignment (options.align.method; gps when a survey has no image)
//   → minimum view set → one registration per selected pair (RegisterPair), each stored in
//   its own transaction with its files under the cache's comparisons/<id>/<index>/.
// A re-run with the same options resumes: the stored alignment and view set are reused and
// stored pairs are skipped (`reused`), so it ends with the same result.
struct CompareOptions {
  align::AlignOptions align;  // method slam by default
  cover::ViewSetOptions viewset;
  PairRegistrationOptions registration;
  // Pairs registered at once; 0: the engine's threads. With more than one, each pair's SIFT
  // Flow runs on one thread (pairs in parallel scale better than one pair's levels).
  int jobs = 0;
  void Check() const;
};

// Hex digests of everything that changes a step's result: equal key = nothing to redo.
std::string AlignmentKey(const align::AlignOptions& options);
std::string ViewSetKey(int64_t alignment, const cover::ViewSetOptions& options);
std::string ComparisonKey(const CompareOptions& options);  // not jobs nor threads
std::string PairKey(const std::string& comparison_key, seq_t a_seq, seq_t b_seq);

struct CompareSummary {
  int64_t comparison = 0;  // the id every later command takes
  std::string a;
  std::string b;
  std::string method;  // the coarse alignment's method used
  int candidates = 0;  // pairs of the coarse alignment
  int selected = 0;    // pairs of the view set
  double coverage = 0.0;
  int registered = 0;                 // pairs stored (this run's and earlier runs')
  int reused = 0;                     // of which stored by an earlier run
  std::vector<std::string> failures;  // "pair K (a_seq A, b_seq B): why" per pair not registered
  project::QualityCounts quality;
  double time_s = 0.0;
};

// Runs the comparison of b onto a (survey ids of `project`) on `engine`. feedback (optional):
// overall progress, and Cancel() stops every task within a second (rivage::Cancelled, the
// comparison marked cancelled, every pair stored so far kept). Throws rivage::Error naming
// the step that failed (the comparison is then marked failed); a pair that cannot be
// registered does not stop the others (it goes to failures).
CompareSummary CompareSurveys(project::Project& project, engine::Engine& engine,
                              const std::string& a, const std::string& b,
                              const CompareOptions& options, Feedback* feedback = nullptr);

// The pairs of surveys `--consecutive` (each with the next by date) and `--all` (every
// ordered pair a < b by date) compare, from the project's surveys.
std::vector<std::pair<std::string, std::string>> ConsecutiveSurveyPairs(project::Project& project);
std::vector<std::pair<std::string, std::string>> AllSurveyPairs(project::Project& project);

}  // namespace rivage::compare
