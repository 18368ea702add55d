#pragma once

#include <string>
#include <unordered_map>

#include "core/geometry/camera_model.h"
#include "core/survey/frame.h"
#include "core/util/diagnostics.h"

namespace rivage {

// Checks the importers share, so that a row neither format can mean is refused the same way.

// Positions beyond this (metres, UTM or local) are refused: no lake is 100,000 km across, and
// 1e308 once went through as a frame.
inline constexpr double kMaxCoordinateM = 1e8;
// The largest plausible image side and focal length, pixels.
inline constexpr int kMaxImageSide = 16384;
inline constexpr double kMaxFocalPx = 1e5;

// Empty when the intrinsics can be a real camera, else why not (for a warning).
std::string CameraProblem(double width, double height, double fx, double fy, double cx, double cy);

// Remembers the line of each image number: a second row with the same seq names the same
// image, which SLAM would then use twice.
class DuplicateSeqs {
 public:
  // 0 the first time `seq` is seen, else the line it was first seen on.
  int FirstLine(seq_t seq, int line) {
    const auto [it, inserted] = lines_.emplace(seq, line);
    return inserted ? 0 : it->second;
  }

 private:
  std::unordered_map<seq_t, int> lines_;
};

// The summary warning of missing images, one wording for the importers and the verifier
// (VerifyFrameImages replaces it when it finds more).
std::string MissingImagesMessage(int missing, size_t frames);
bool IsMissingImagesMessage(const Diagnostic& d);

}  // namespace rivage
