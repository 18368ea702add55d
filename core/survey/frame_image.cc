#include "core/survey/frame_image.h"

#include <cstdio>

#include "core/util/error.h"
#include "core/util/image_io.h"

namespace rivage {
namespace {

// Returns an empty string when the file looks like a whole JPEG, else what is wrong.
std::string JpegProblem(const std::string& path) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return "cannot open";
  unsigned char head[3] = {0, 0, 0}, tail[2] = {0, 0};
  const size_t got_head = std::fread(head, 1, 3, file);
  std::string problem;
  if (got_head < 3 || head[0] != 0xFF || head[1] != 0xD8 || head[2] != 0xFF) {
    problem = "not a JPEG file (no start-of-image marker)";
  } else if (std::fseek(file, -2, SEEK_END) != 0 || std::fread(tail, 1, 2, file) != 2 ||
             tail[0] != 0xFF || tail[1] != 0xD9) {
    problem = "truncated JPEG (no end-of-image marker)";
  }
  std::fclose(file);
  return problem;
}

}  // namespace

cv::Mat LoadFrameImage(const Survey& survey, const Frame& frame) {
  const std::string path = survey.ImagePath(frame);
  if (!frame.has_image()) throw Error(path + ": image missing");
  return ReadImage(path, ImageMode::kColor);  // throws "<path>: cannot read image (...)"
}

int VerifyFrameImages(Survey* survey, ImportReport* report, Feedback* feedback) {
  int bad = 0;
  const size_t n = survey->frames.size();
  for (size_t i = 0; i < n; ++i) {
    Frame& f = survey->frames[i];
    if (feedback != nullptr && i % 256 == 0) {
      feedback->ThrowIfCancelled();
      feedback->SetProgress(static_cast<double>(i) / n, "verifying images");
    }
    if (!f.has_image()) continue;
    const std::string path = survey->ImagePath(f);
    const std::string problem = JpegProblem(path);
    if (problem.empty()) continue;
    ++bad;
    report->diagnostics.Warn(
        path, 0,
        problem + " (frame of " + report->source + " line " + std::to_string(f.source_line) + ")");
    f.flags |= kFlagImageMissing;
  }
  if (bad > 0) CountFrames(survey->frames, report);
  if (feedback != nullptr) feedback->SetProgress(1.0, "verifying images");
  return bad;
}

}  // namespace rivage
