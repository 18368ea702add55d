#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/slam/slam_options.h"
#include "core/slam/slam_types.h"
#include "core/survey/survey.h"

namespace rivage::slam {

struct FrameSelection {
  std::vector<SlamFrame> frames;
  int step = 1;  // rows per used frame
  int segments = 0;
  std::map<std::string, int> skipped;  // reason -> rows not used
};

// The step used for a survey: options.frame_step, or (when 0) the smallest that puts at least
// auto_step_interval_s between used frames, from the median row interval.
int ChooseFrameStep(const Survey& survey, const SlamOptions& options);

// Picks the frames SLAM uses: one every `step` rows' worth of time among frames with an image,
// the camera set on a side and time running forward. Frames with a stale GPS reading are used
// without a GPS prior. A new segment starts where the camera pans or the gap exceeds
// max_gap_s; tracks do not cross segments.
FrameSelection SelectSlamFrames(const Survey& survey, const SlamOptions& options);

}  // namespace rivage::slam
