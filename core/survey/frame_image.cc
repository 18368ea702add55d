#include "core/survey/frame_image.h"

#include <cstdio>

#include <cmath>

#include "core/survey/import_checks.h"
#include "core/util/error.h"
#include "core/util/image_io.h"
#include "core/util/text.h"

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
    const std::string where =
        " (frame of " + report->source + " line " + std::to_string(f.source_line) + ")";
    std::string problem = JpegProblem(path);
    if (problem.empty()) {
      // The camera model (its pixels) must describe the image: a resized image keeps the
      // aspect ratio and is used at scale (with a warning); another one is unusable.
      const CameraModel& c = survey->camera;
      cv::Size size;
      try {
        size = ReadImageSize(path);
      } catch (const Error& e) {
        problem = e.what();
      }
      if (problem.empty() && (size.width != c.width || size.height != c.height)) {
        const double aspect = static_cast<double>(size.width) / size.height,
                     camera_aspect = static_cast<double>(c.width) / c.height;
        const std::string sizes = StringPrintf("image is %dx%d but the camera is %dx%d", size.width,
                                               size.height, c.width, c.height);
        if (std::abs(aspect / camera_aspect - 1) <= 0.01) {
          report->diagnostics.Warn(path, 0, sizes + ": used at scale" + where);
          continue;
        }
        problem = sizes + ", another aspect ratio";
      }
    }
    if (problem.empty()) continue;
    ++bad;
    report->diagnostics.Warn(path, 0, problem + where);
    f.flags |= kFlagImageMissing;
  }
  if (bad > 0) {
    CountFrames(survey->frames, report);
    // The importer's summary counted only the missing files: restate it with these.
    Diagnostics updated;
    for (const Diagnostic& d : report->diagnostics.warnings()) {
      if (IsMissingImagesMessage(d))
        updated.Warn(d.file, d.line, MissingImagesMessage(report->images_missing, n));
      else
        updated.Warn(d.file, d.line, d.message);
    }
    bool restated = false;
    for (const Diagnostic& d : report->diagnostics.warnings())
      restated |= IsMissingImagesMessage(d);
    if (!restated) updated.Warn(survey->root, 0, MissingImagesMessage(report->images_missing, n));
    for (const Diagnostic& d : report->diagnostics.errors())
      updated.Fail(d.file, d.line, d.message);
    report->diagnostics = updated;
  }
  if (feedback != nullptr) feedback->SetProgress(1.0, "verifying images");
  return bad;
}

}  // namespace rivage
