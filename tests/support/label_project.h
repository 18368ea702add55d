#pragma once

#include <filesystem>
#include <string>

#include "core/project/project.h"
#include "core/util/error.h"
#include "tests/support/temp_dir.h"

namespace rivage::testing {

// The message of the rivage::Error that `fn` throws ("" when it throws none).
template <typename F>
std::string ErrorMessageOf(F&& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Surveys 140616 / 140707 (folders that need not exist) and one comparison of `pairs`
// registered pairs (a_seq 100 + k, b_seq 200 + k); returns the comparison's id.
inline int64_t PopulateLabelProject(project::Project* p, int pairs) {
  for (const std::string id : {"140616", "140707"}) {
    project::SurveyRecord s;
    s.id = id;
    s.root = "/nonexistent/" + id;
    s.date = "2014-" + id.substr(2, 2) + "-" + id.substr(4, 2);
    s.source = s.root + "/image_auxilliary.csv";
    p->StoreSurvey(s);
  }
  const auto c = p->FindOrCreateComparison("140616", "140707", "slam", "k");
  for (int k = 0; k < pairs; ++k) {
    project::PairRecord r;
    r.comparison = c.id;
    r.index = k;
    r.a_seq = 100 + k;
    r.b_seq = 200 + k;
    r.warp = "w.png";
    r.key = "k";
    p->StorePair(r);
  }
  return c.id;
}

// Surveys 140106 and 140120, both copies of the Symphony sample (under dir/data/), and one
// finished comparison of `pairs` pairs: pair k is frame 5783 + k of the first onto 5784 + k
// of the second (frames with images for k < 6), its warp "warped.png" in the cache (not
// written here). Returns the comparison's id.
inline int64_t PopulateSampleProject(project::Project* p, const TempDir& dir, int pairs) {
  for (const char* id : {"140106", "140120"}) {
    const std::string root = dir / (std::string("data/") + id);
    std::filesystem::create_directories(root);
    std::filesystem::copy(SymphonySample(), root, std::filesystem::copy_options::recursive);
    project::SurveyRecord record;
    record.id = id;
    record.root = root;
    record.date = std::string("2014-") + std::string(id + 2, 2) + "-" + (id + 4);
    p->StoreSurvey(record);
  }
  project::ComparisonRecord c = p->FindOrCreateComparison("140106", "140120", "gps", "test");
  c.status = project::ComparisonStatus::kDone;
  p->UpdateComparison(c);
  for (int k = 0; k < pairs; ++k) {
    project::PairRecord pair;
    pair.comparison = c.id;
    pair.index = k;
    pair.a_seq = 5783 + k;
    pair.b_seq = 5784 + k;
    pair.warp = "warped.png";
    pair.key = "k" + std::to_string(k);
    p->StorePair(pair);
  }
  return c.id;
}

}  // namespace rivage::testing
