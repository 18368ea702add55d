#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/align/alignment.h"
#include "core/survey/frame.h"

// The rows of a project file (docs/project-file.md), one struct per table. Times are ISO 8601
// UTC strings ("2026-12-15T08:06:52Z"); ids of surveys are their YYMMDD folder names; every
// other id is the integer the project assigns.
namespace rivage::project {

// The automatic (and, later, labelled) quality of a registered pair (paper §6.4).
enum class Quality { kPrecise = 0, kCoarse = 1, kMisaligned = 2 };
const char* QualityName(Quality quality);  // "precise", "coarse", "misaligned"
// nullopt when `name` is none of QualityName()'s.
std::optional<Quality> QualityFromName(std::string_view name);

struct SurveyRecord {
  std::string id;      // the YYMMDD folder name
  std::string root;    // absolute path of the survey folder (the data stays there)
  std::string date;    // YYYY-MM-DD; empty when the id is not a date
  std::string source;  // the file imported (image_auxilliary.csv or survey.csv)
  int rows = 0;
  int frames = 0;
  int rejected = 0;  // rows refused by the importer
  int images_found = 0;
  int images_missing = 0;
  int flagged = 0;
  int warnings = 0;
  int errors = 0;
  std::string report_json;  // the whole import report, diagnostics included (JSON object)
  std::string imported_at;
};

// A coarse alignment of survey b onto a (core/align): the matches, in a's frame order.
struct AlignmentRecord {
  int64_t id = 0;  // set by Project::StoreAlignment
  std::string a;
  std::string b;
  std::string method;       // "gps", "slam", ...
  std::string options_key;  // hash of the method's options: a, b, method, key name one alignment
  std::vector<align::FrameMatch> matches;
  double time_s = 0.0;
  std::string created_at;
};

struct ViewPair {
  seq_t a_seq = 0;
  seq_t b_seq = 0;
};

// A minimum view set (core/cover) over an alignment: the chosen pairs, in a's frame order.
struct ViewSetRecord {
  int64_t id = 0;         // set by Project::StoreViewSet
  int64_t alignment = 0;  // the AlignmentRecord it was drawn from (0: none stored)
  std::string a;
  std::string b;
  std::string options_key;
  int candidates = 0;     // similar-view pairs considered
  double coverage = 0.0;  // share of the co-visible shore covered, [0, 1]
  double time_s = 0.0;
  std::vector<ViewPair> pairs;
  std::string created_at;
};

enum class ComparisonStatus { kRunning = 0, kDone = 1, kFailed = 2, kCancelled = 3 };
const char* ComparisonStatusName(ComparisonStatus status);  // "running", "done", ...

// Survey b (target) registered onto survey a (reference). `id` is the integer that
// `compare --json` prints and every later command takes.
struct ComparisonRecord {
  int64_t id = 0;  // set by Project::FindOrCreateComparison
  std::string a;
  std::string b;
  std::string method;       // the coarse alignment's method
  std::string options_key;  // hash of every option of the comparison; a re-run with the same
                            // a, b, method and key resumes this comparison
  ComparisonStatus status = ComparisonStatus::kRunning;
  int64_t alignment = 0;  // 0: not yet
  int64_t viewset = 0;    // 0: not yet
  int candidates = 0;
  int selected = 0;
  int registered = 0;
  int reused = 0;
  double coverage = 0.0;
  double time_s = 0.0;
  std::string error;  // why it failed, when it did
  std::string created_at;
  std::string updated_at;
};

// One registered pair of a comparison. File paths are relative to the project's cache folder.
struct PairRecord {
  int64_t comparison = 0;
  int index = 0;    // from 0, in the reference survey's order
  seq_t a_seq = 0;  // the frames the local search chose (§6.2)
  seq_t b_seq = 0;
  std::string flow;         // .flo of b onto a
  std::string warp;         // b warped onto a (image)
  std::string consistency;  // forward-backward consistency map (image)
  double energy = 0.0;
  double consistent_fraction = 0.0;        // share of pixels passing the forward-backward check
  Quality quality = Quality::kMisaligned;  // the automatic guess
  std::string key;  // hash of the pair's inputs and options: equal key = nothing to redo
  double time_s = 0.0;
  std::string created_at;
};

struct QualityCounts {
  int precise = 0;
  int coarse = 0;
  int misaligned = 0;
  int total() const { return precise + coarse + misaligned; }
};

struct ProjectCounts {
  int surveys = 0;
  int alignments = 0;
  int viewsets = 0;
  int comparisons = 0;
  int pairs = 0;
  QualityCounts quality;
};

}  // namespace rivage::project
