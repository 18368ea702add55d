#include "core/align/align_surveys.h"

#include "core/align/appearance_align.h"
#include "core/align/pose_align.h"
#include "core/util/text.h"
#include "core/util/timer.h"

namespace rivage::align {

AlignResult AlignSurveysDetailed(const Survey& a, const Survey& b, const AlignOptions& options,
                                 Feedback* feedback) {
  options.Check();
  const Timer timer;
  if (a.frames.empty()) throw Error("survey " + a.id + " (" + a.root + ") has no frame");
  if (b.frames.empty()) throw Error("survey " + b.id + " (" + b.root + ") has no frame");
  AlignResult result;
  result.alignment.method = AlignMethodName(options.method);
  result.alignment.a_id = a.id;
  result.alignment.b_id = b.id;
  if (IsAppearanceMethod(options.method)) {
    AlignByAppearance(a, b, options, feedback, &result);
  } else {
    AlignByPose(a, b, options, feedback, &result);
  }
  AlignStats& s = result.stats;
  s.frames_a = static_cast<int>(result.matrix.rows());
  s.frames_b = static_cast<int>(result.matrix.cols());
  s.pairs_total = static_cast<int64_t>(s.frames_a) * s.frames_b;
  s.time_s = timer.ElapsedSeconds();
  if (s.pairs_scored == 0 || result.alignment.matches.empty()) {
    throw NoOverlap(StringPrintf(
        "surveys %s and %s do not overlap: no frame of %s has a frame of %s within %g m and %g "
        "degrees",
        a.id.c_str(), b.id.c_str(), a.id.c_str(), b.id.c_str(), options.window_m,
        options.window_deg));
  }
  if (feedback) feedback->SetProgress(1.0, "aligned");
  return result;
}

}  // namespace rivage::align
