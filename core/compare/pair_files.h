#pragma once

#include <string>

#include "core/compare/pair_registration.h"

namespace rivage::compare {

// The bulky results of one registered pair, in a folder of the project's cache: flow.flo
// (Middlebury, A's pixels -> B), warped.png (B's frame warped onto A's), consistency.png
// (255 = forward-backward consistent) and, when there was one, mask.png (the shore mask).
// The folder appears whole or not at all: the files go to a temporary sibling folder that is
// then renamed (a folder left by an earlier attempt is replaced).
void WritePairFiles(const std::string& dir, const RegisteredPair& pair);

// The file names inside a pair's folder.
inline constexpr char kPairFlowFile[] = "flow.flo";
inline constexpr char kPairWarpedFile[] = "warped.png";
inline constexpr char kPairConsistencyFile[] = "consistency.png";
inline constexpr char kPairMaskFile[] = "mask.png";

}  // namespace rivage::compare
