#include "core/flow/flicker_gif.h"

#include <gif_lib.h>

#include <memory>

#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

namespace rivage::flow {
namespace {

// Closes the file on every path out (EGifCloseFile also frees the handle).
struct GifCloser {
  void operator()(GifFileType* gif) const {
    int error = 0;
    EGifCloseFile(gif, &error);
  }
};

void Check(int status, GifFileType* gif, const std::string& path, const char* what) {
  if (status != GIF_OK)
    throw Error(path + ": cannot write the GIF (" + what + "): " + GifErrorString(gif->Error));
}

}  // namespace

void WriteFlickerGif(const std::string& path, const std::vector<cv::Mat>& frames, int delay_cs) {
  RIVAGE_CHECK(!frames.empty(), path + ": no frames for the GIF");
  const int w = frames[0].cols, h = frames[0].rows;
  RIVAGE_CHECK(w > 0 && h > 0 && w < 65536 && h < 65536, path + ": bad GIF size");
  bool colour = false;
  for (const cv::Mat& frame : frames) {
    RIVAGE_CHECK(frame.cols == w && frame.rows == h && frame.depth() == CV_8U &&
                     (frame.channels() == 1 || frame.channels() == 3),
                 path + ": GIF frames must be 8-bit gray or BGR and the same size");
    colour = colour || frame.channels() == 3;
  }
  // Every frame's palette indices, one frame after the other, and the one palette.
  const size_t pixels = static_cast<size_t>(w) * h;
  std::vector<GifByteType> indices(pixels * frames.size());
  std::vector<GifColorType> palette(256);
  int palette_size = 256;
  if (!colour) {
    for (int i = 0; i < 256; ++i)
      palette[i] = {static_cast<GifByteType>(i), static_cast<GifByteType>(i),
                    static_cast<GifByteType>(i)};
    for (size_t f = 0; f < frames.size(); ++f) {
      cv::Mat index(h, w, CV_8U, indices.data() + f * pixels);
      frames[f].copyTo(index);
    }
  } else {
    // All frames stacked into one image, so that the median cut sees every colour.
    std::vector<GifByteType> red(indices.size()), green(indices.size()), blue(indices.size());
    for (size_t f = 0; f < frames.size(); ++f) {
      cv::Mat bgr;
      if (frames[f].channels() == 3) {
        bgr = frames[f];
      } else {
        cv::cvtColor(frames[f], bgr, cv::COLOR_GRAY2BGR);
      }
      cv::Mat planes[3] = {cv::Mat(h, w, CV_8U, blue.data() + f * pixels),
                           cv::Mat(h, w, CV_8U, green.data() + f * pixels),
                           cv::Mat(h, w, CV_8U, red.data() + f * pixels)};
      cv::split(bgr, planes);
    }
    if (GifQuantizeBuffer(static_cast<unsigned>(w), static_cast<unsigned>(h * frames.size()),
                          &palette_size, red.data(), green.data(), blue.data(), indices.data(),
                          palette.data()) != GIF_OK)
      throw Error(path + ": cannot reduce the frames to 256 colours");
  }

  int error = 0;
  std::unique_ptr<GifFileType, GifCloser> gif(EGifOpenFileName(path.c_str(), false, &error));
  if (!gif) throw Error(path + ": cannot open for writing: " + GifErrorString(error));
  EGifSetGifVersion(gif.get(), true);
  ColorMapObject* map = GifMakeMapObject(256, palette.data());
  if (map == nullptr) throw Error(path + ": out of memory for the GIF palette");
  const int screen = EGifPutScreenDesc(gif.get(), w, h, 8, 0, map);
  GifFreeMapObject(map);
  Check(screen, gif.get(), path, "screen");
  // NETSCAPE2.0 application extension: loop forever.
  const GifByteType loop[3] = {1, 0, 0};
  Check(EGifPutExtensionLeader(gif.get(), APPLICATION_EXT_FUNC_CODE), gif.get(), path, "loop");
  Check(EGifPutExtensionBlock(gif.get(), 11, "NETSCAPE2.0"), gif.get(), path, "loop");
  Check(EGifPutExtensionBlock(gif.get(), 3, loop), gif.get(), path, "loop");
  Check(EGifPutExtensionTrailer(gif.get()), gif.get(), path, "loop");
  for (size_t f = 0; f < frames.size(); ++f) {
    GraphicsControlBlock gcb;
    gcb.DisposalMode = DISPOSAL_UNSPECIFIED;
    gcb.UserInputFlag = false;
    gcb.DelayTime = delay_cs;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    EGifGCBToExtension(&gcb, extension);
    Check(EGifPutExtension(gif.get(), GRAPHICS_EXT_FUNC_CODE, 4, extension), gif.get(), path,
          "frame delay");
    Check(EGifPutImageDesc(gif.get(), 0, 0, w, h, false, nullptr), gif.get(), path, "frame");
    for (int y = 0; y < h; ++y) {
      Check(EGifPutLine(gif.get(), indices.data() + f * pixels + static_cast<size_t>(y) * w, w),
            gif.get(), path, "pixels");
    }
  }
  GifFileType* raw = gif.release();
  if (EGifCloseFile(raw, &error) != GIF_OK)
    throw Error(path + ": cannot write the GIF: " + GifErrorString(error));
}

}  // namespace rivage::flow
