#include "core/survey/import_checks.h"

#include <cmath>

#include "core/util/text.h"

namespace rivage {

std::string CameraProblem(double width, double height, double fx, double fy, double cx, double cy) {
  auto whole_side = [](double v) { return v >= 1 && v <= kMaxImageSide && v == std::floor(v); };
  if (!whole_side(width) || !whole_side(height))
    return StringPrintf("image size %gx%g is not whole pixels in [1, %d]", width, height,
                        kMaxImageSide);
  if (!(fx > 0 && fx <= kMaxFocalPx && fy > 0 && fy <= kMaxFocalPx))
    return StringPrintf("focal length %g, %g px is not in (0, %g]", fx, fy, kMaxFocalPx);
  if (!(cx >= 0 && cx <= width && cy >= 0 && cy <= height))
    return StringPrintf("principal point %g, %g is outside the %gx%g image", cx, cy, width, height);
  return {};
}

std::string MissingImagesMessage(int missing, size_t frames) {
  return StringPrintf("%d of %zu images are missing or unreadable", missing, frames);
}

bool IsMissingImagesMessage(const Diagnostic& d) {
  return EndsWith(d.message, " images are missing or unreadable");
}

}  // namespace rivage
