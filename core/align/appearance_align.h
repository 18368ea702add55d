#pragma once

#include "core/align/align_surveys.h"

namespace rivage::align {

// The appearance methods in the VideoSnapping framework (§5.3): both surveys sampled at
// step_s, a cost per pair inside the GPS + compass window (features cached per survey, pairs
// on all cores), then the best monotone path (sequence_path.h). Frames without an image, or
// whose image fails to decode, are skipped and counted. Fills result's matrix, path, stats
// and alignment.
void AlignByAppearance(const Survey& a, const Survey& b, const AlignOptions& options,
                       Feedback* feedback, AlignResult* result);

}  // namespace rivage::align
