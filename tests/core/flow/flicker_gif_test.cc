#include "core/flow/flicker_gif.h"

#include <gif_lib.h>

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "core/util/error.h"

namespace rivage {
namespace {

// A GIF decoded by giflib: each frame as BGR, its delay, and whether it loops.
struct DecodedGif {
  int width = 0, height = 0;
  std::vector<cv::Mat> frames;
  std::vector<int> delays;
  bool loops = false;
};

DecodedGif Decode(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  if (gif == nullptr) throw Error(path + ": " + GifErrorString(error));
  DecodedGif out;
  if (DGifSlurp(gif) != GIF_OK) {
    DGifCloseFile(gif, &error);
    throw Error(path + ": cannot decode");
  }
  out.width = gif->SWidth;
  out.height = gif->SHeight;
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& image = gif->SavedImages[i];
    const ColorMapObject* map =
        image.ImageDesc.ColorMap ? image.ImageDesc.ColorMap : gif->SColorMap;
    cv::Mat bgr(image.ImageDesc.Height, image.ImageDesc.Width, CV_8UC3);
    for (int p = 0; p < bgr.rows * bgr.cols; ++p) {
      const GifColorType c = map->Colors[image.RasterBits[p]];
      bgr.at<cv::Vec3b>(p / bgr.cols, p % bgr.cols) = cv::Vec3b(c.Blue, c.Green, c.Red);
    }
    out.frames.push_back(bgr);
    GraphicsControlBlock gcb;
    out.delays.push_back(DGifSavedExtensionToGCB(gif, i, &gcb) == GIF_OK ? gcb.DelayTime : -1);
    for (int e = 0; e < image.ExtensionBlockCount; ++e) {
      const ExtensionBlock& block = image.ExtensionBlocks[e];
      if (block.Function == APPLICATION_EXT_FUNC_CODE && block.ByteCount == 11 &&
          std::string(reinterpret_cast<const char*>(block.Bytes), 11) == "NETSCAPE2.0")
        out.loops = true;
    }
  }
  DGifCloseFile(gif, &error);
  return out;
}

int MaxDifference(const cv::Mat& a, const cv::Mat& b) {
  return static_cast<int>(cv::norm(a, b, cv::NORM_INF));
}

// The flicker GIF keeps the registered pair's colours (the hand-written encoder it replaced
// wrote grey only): a colour image and a grey one share one palette.
TEST(FlickerGif, KeepsColoursAndLoopsThroughGiflib) {
  cv::Mat a(30, 40, CV_8UC3);
  const cv::Vec3b colours[] = {{0, 0, 255}, {0, 200, 0}, {255, 0, 0}, {40, 180, 230}};
  for (int y = 0; y < a.rows; ++y)
    for (int x = 0; x < a.cols; ++x) a.at<cv::Vec3b>(y, x) = colours[x / 10];
  cv::Mat b(30, 40, CV_8U);
  for (int y = 0; y < b.rows; ++y)
    for (int x = 0; x < b.cols; ++x) b.at<uint8_t>(y, x) = static_cast<uint8_t>(x * 6);
  const std::string path = ::testing::TempDir() + "/flicker.gif";
  flow::WriteFlickerGif(path, {a, b}, 50);
  const DecodedGif gif = Decode(path);
  EXPECT_EQ(gif.width, 40);
  EXPECT_EQ(gif.height, 30);
  ASSERT_EQ(gif.frames.size(), 2u);
  EXPECT_EQ(gif.delays, (std::vector<int>{50, 50}));
  EXPECT_TRUE(gif.loops);
  // Median cut on 5 bits per channel: within 8 levels.
  EXPECT_LE(MaxDifference(gif.frames[0], a), 8);
  cv::Mat b_bgr;
  cv::merge(std::vector<cv::Mat>{b, b, b}, b_bgr);
  EXPECT_LE(MaxDifference(gif.frames[1], b_bgr), 8);
  EXPECT_EQ(gif.frames[0].at<cv::Vec3b>(5, 5)[2] > 240 && gif.frames[0].at<cv::Vec3b>(5, 5)[0] < 8,
            true)
      << "the red stripe is red";
}

TEST(FlickerGif, GreyFramesKeepEveryLevel) {
  cv::Mat a(16, 16, CV_8U), b(16, 16, CV_8U);
  for (int p = 0; p < 256; ++p) {
    a.at<uint8_t>(p / 16, p % 16) = static_cast<uint8_t>(p);
    b.at<uint8_t>(p / 16, p % 16) = static_cast<uint8_t>(255 - p);
  }
  const std::string path = ::testing::TempDir() + "/grey.gif";
  flow::WriteFlickerGif(path, {a, b}, 20);
  const DecodedGif gif = Decode(path);
  ASSERT_EQ(gif.frames.size(), 2u);
  cv::Mat a_bgr, b_bgr;
  cv::merge(std::vector<cv::Mat>{a, a, a}, a_bgr);
  cv::merge(std::vector<cv::Mat>{b, b, b}, b_bgr);
  EXPECT_EQ(MaxDifference(gif.frames[0], a_bgr), 0);
  EXPECT_EQ(MaxDifference(gif.frames[1], b_bgr), 0);
  EXPECT_EQ(gif.delays, (std::vector<int>{20, 20}));
}

TEST(FlickerGif, RefusesMismatchedFramesAndUnwritablePaths) {
  const cv::Mat a(10, 12, CV_8U, cv::Scalar(3));
  const std::string path = ::testing::TempDir() + "/bad.gif";
  EXPECT_THROW(flow::WriteFlickerGif(path, {a, cv::Mat(10, 10, CV_8U)}), Error);
  EXPECT_THROW(flow::WriteFlickerGif(path, {}), Error);
  try {
    flow::WriteFlickerGif("/nonexistent/dir/f.gif", {a});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/dir/f.gif: cannot open for writing", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace rivage
