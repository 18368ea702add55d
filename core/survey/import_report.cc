#include "core/survey/import_report.h"

namespace rivage {

void CountFrames(const std::vector<Frame>& frames, ImportReport* report) {
  report->images_found = report->images_missing = report->flagged = 0;
  report->flag_counts.clear();
  for (const Frame& f : frames) {
    if (f.has_image())
      ++report->images_found;
    else
      ++report->images_missing;
    if (!f.valid()) ++report->flagged;
    for (FrameFlag flag : kAllFrameFlags)
      if (f.flags & flag) ++report->flag_counts[FrameFlagName(flag)];
  }
}

}  // namespace rivage
