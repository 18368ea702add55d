#pragma once

#include <cstdint>
#include <string>

namespace rivage {

using frame_t = uint32_t;  // index of a frame within its survey
using seq_t = int64_t;     // the recorder's image number (names the image file)

// Why a frame is not usable as is. Flagged frames are kept, never dropped.
enum FrameFlag : uint32_t {
  kFlagNone = 0,
  kFlagCameraMoving = 1u << 0,      // pan not at a side (+-pi/2): camera in transition
  kFlagGpsRepeat = 1u << 1,         // position identical to the previous reading
  kFlagTimeNotMonotonic = 1u << 2,  // timestamp not after the previous frame's
  kFlagTiltUnset = 1u << 3,         // tilt not yet at its survey value
  kFlagImageMissing = 1u << 4,      // no image file for this frame
};

// Stable machine names for JSON and reports, one per flag bit.
const char* FrameFlagName(FrameFlag flag);
inline constexpr FrameFlag kAllFrameFlags[] = {
    kFlagCameraMoving, kFlagGpsRepeat, kFlagTimeNotMonotonic, kFlagTiltUnset, kFlagImageMissing};

// One reading of the boat: time, image, boat pose, camera angles and rates. Positions are in
// the survey's local metric frame (east, north; metres from the survey's GeoOrigin).
struct Frame {
  double t = 0.0;  // seconds (UNIX time for Symphony surveys)
  seq_t seq = 0;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // boat yaw, ENU radians (from east, counter-clockwise)
  double pan = 0.0;    // camera pan, radians (+pi/2 starboard)
  double tilt = 0.0;   // camera tilt, radians
  double omega = 0.0;  // yaw rate, rad/s
  double battery = 0.0;
  double rc = 0.0;
  uint32_t flags = kFlagNone;
  int source_line = 0;  // line in the source file, for messages
  std::string image;    // path relative to the survey folder

  bool valid() const { return flags == kFlagNone; }
  bool has_image() const { return (flags & kFlagImageMissing) == 0; }
};

}  // namespace rivage
