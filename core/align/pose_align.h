#pragma once

#include "core/align/align_surveys.h"

namespace rivage::align {

// The pose methods (§5.1): d between every frame of A (sampled at step_s) and B's frames
// in the window, then eq. 1's argmin per frame of A. gps: raw GPS position and compass; slam:
// the SLAM positions and the shore points each frame observed (<survey>/slam/, produced first
// by options.run_slam when missing). Fills result's matrix, path and alignment.
void AlignByPose(const Survey& a, const Survey& b, const AlignOptions& options, Feedback* feedback,
                 AlignResult* result);

}  // namespace rivage::align
