#pragma once

#include <string>

#include "core/project/project.h"
#include "core/util/error.h"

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

}  // namespace rivage::testing
