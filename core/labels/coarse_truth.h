#pragma once

#include "core/survey/survey.h"

namespace rivage::labels {

// Where the coarse-alignment ground-truth labelling (paper §5.4) starts for a frame of the
// reference: the target's frame closest by GPS and compass, i.e. the nearest in position
// among the frames whose viewing direction is within max_angle_deg of the reference
// frame's; the nearest in position when none is. The person then scrolls from there.
struct CoarseStartOptions {
  double max_angle_deg = 30.0;  // the camera looks at the same shore
  void Check() const;
};

// Index into target.frames, or -1 when the target has no frame.
int CoarseStartFrame(const Survey& reference, const Frame& frame, const Survey& target,
                     const CoarseStartOptions& options = {});

}  // namespace rivage::labels
