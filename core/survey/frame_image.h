#pragma once

#include <string>

#include "core/survey/import_report.h"
#include "core/survey/survey.h"
#include "core/util/feedback.h"

namespace cv {
class Mat;
}

namespace rivage {

// Decodes a frame's image (BGR, 8-bit). Throws rivage::Error naming the file when it is
// missing or cannot be decoded.
cv::Mat LoadFrameImage(const Survey& survey, const Frame& frame);

// Checks every present image without decoding it: a JPEG must start with the SOI marker and
// end with EOI (a truncated copy does not). Bad files get a warning naming the file and the
// CSV line of their frame, and the frame is flagged image_missing. Returns the number found bad.
int VerifyFrameImages(Survey* survey, ImportReport* report, Feedback* feedback = nullptr);

}  // namespace rivage
