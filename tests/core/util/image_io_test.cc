#include "core/util/image_io.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/util/error.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_paths.h"
#include "tests/support/time_budget.h"

namespace rivage {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "image_io_" + std::to_string(getpid()) + "_" + name;
}

cv::Mat Pattern(int type) {
  cv::Mat m(37, 53, type);
  cv::RNG rng(7);
  rng.fill(m, cv::RNG::UNIFORM, 0, 256);
  return m;
}

TEST(ImageIo, PngRoundTripsExactly) {
  for (int type : {CV_8UC1, CV_8UC3}) {
    const cv::Mat m = Pattern(type);
    const std::string path = TempPath("a.png");
    WriteImage(path, m);
    const cv::Mat back = ReadImage(path, type == CV_8UC1 ? ImageMode::kGray : ImageMode::kColor);
    ASSERT_EQ(back.type(), type);
    EXPECT_EQ(cv::norm(m, back, cv::NORM_INF), 0.0);
    std::remove(path.c_str());
  }
}

TEST(ImageIo, DecodesLikeOpenCv) {
  // Files written by OpenCV (the tests' and users' inputs) decode to the same pixels.
  const cv::Mat m = Pattern(CV_8UC3);
  for (const std::string ext : {".png", ".jpg"}) {
    const std::string path = TempPath("cv" + ext);
    ASSERT_TRUE(cv::imwrite(path, m));
    EXPECT_EQ(cv::norm(ReadImage(path, ImageMode::kColor), cv::imread(path, cv::IMREAD_COLOR),
                       cv::NORM_INF),
              0.0)
        << ext;
    // Colour PNG to gray: cvtColor here, libpng's rgb_to_gray in OpenCV (±1 grey level).
    EXPECT_LE(cv::norm(ReadImage(path, ImageMode::kGray), cv::imread(path, cv::IMREAD_GRAYSCALE),
                       cv::NORM_INF),
              ext == ".png" ? 1.0 : 0.0)
        << ext;
    std::remove(path.c_str());
  }
}

TEST(ImageIo, JpegIsCloseAndDeterministic) {
  cv::Mat m(64, 80, CV_8UC3, cv::Scalar(40, 120, 200));
  const std::string p1 = TempPath("1.jpg"), p2 = TempPath("2.jpg");
  WriteImage(p1, m, 90);
  WriteImage(p2, m, 90);
  const cv::Mat back = ReadImage(p1);
  EXPECT_LE(cv::norm(m, back, cv::NORM_INF), 4.0);
  FILE* f1 = std::fopen(p1.c_str(), "rb");
  FILE* f2 = std::fopen(p2.c_str(), "rb");
  std::string b1(1 << 16, '\0'), b2(1 << 16, '\0');
  b1.resize(std::fread(b1.data(), 1, b1.size(), f1));
  b2.resize(std::fread(b2.data(), 1, b2.size(), f2));
  std::fclose(f1);
  std::fclose(f2);
  EXPECT_EQ(b1, b2);
  std::remove(p1.c_str());
  std::remove(p2.c_str());
}

TEST(ImageIo, BadFilesThrowNamingThePath) {
  const std::string path = TempPath("bad.jpg");
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs("\xFF\xD8\xFF garbage", f);
  std::fclose(f);
  try {
    ReadImage(path);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_THROW(ReadImage(TempPath("missing.png")), Error);
  EXPECT_THROW(WriteImage(TempPath("x.tif"), Pattern(CV_8UC1)), Error);
  std::remove(path.c_str());
}

void Spit(const std::string& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
}

std::string ReadError(const std::string& path) {
  try {
    ReadImage(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string ReadErrorOfBytes(const std::string& bytes) {
  try {
    DecodeImage(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), "p.jpg",
                ImageMode::kColor);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ImageIo, TruncatedJpegIsRefusedNotFilledGrey) {
  const std::string jpeg = testing::ReadBytes(
      testing::SourceDir() + "/resources/data/symphony-sample/140106/0005/0784.jpg");
  ASSERT_GT(jpeg.size(), 20000u);
  const std::string path = TempPath("trunc.jpg");
  Spit(path, jpeg.substr(0, 20000));  // libjpeg alone warns and decodes the rest as grey
  EXPECT_EQ(ReadError(path), path + ": cannot read image (Premature end of JPEG file)");
  EXPECT_THROW(ReadImage(path, ImageMode::kGray), Error);
  Spit(path, jpeg);
  EXPECT_EQ(ReadImage(path).cols, 704);
  EXPECT_EQ(ReadImageSize(path), cv::Size(704, 480));
  std::remove(path.c_str());
}

// Cut short and closed by an end-of-image marker, as a copy tool may leave it: libjpeg reaches
// the marker before the image is complete and only warns (then fills the rest grey).
TEST(ImageIo, JpegCutAndClosedByAMarkerIsRefused) {
  const std::string jpeg = testing::ReadBytes(
      testing::SourceDir() + "/resources/data/symphony-sample/140106/0005/0784.jpg");
  const std::string path = TempPath("cut.jpg");
  Spit(path, jpeg.substr(0, 20000) + "\xFF\xD9");
  EXPECT_EQ(ReadError(path),
            path + ": cannot read image (Corrupt JPEG data: premature end of data segment)");
  std::remove(path.c_str());
}

// Decompression bombs the fuzzer found (tests/fuzz/corpus/image_reader/timeout-*): a few
// hundred bytes claiming 57,536 × 2,818 pixels decoded for seconds. A header that claims far
// more pixels than its bytes can hold is refused before the image is allocated.
TEST(ImageIo, TinyFilesClaimingHugeImagesAreRefusedAtOnce) {
  const std::string bomb = testing::ReadBytes(
      testing::SourceDir() +
      "/tests/fuzz/corpus/image_reader/timeout-89499ffa6ee944988b8bdebea39a2c09ba4295f4");
  ASSERT_EQ(bomb.size(), 261u);
  const auto* bytes = reinterpret_cast<const unsigned char*>(bomb.data());
  const auto started = std::chrono::steady_clock::now();
  for (const ImageMode mode : {ImageMode::kColor, ImageMode::kGray}) {
    try {
      DecodeImage(bytes, bomb.size(), "bomb.jpg", mode);
      ADD_FAILURE() << "decoded";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()),
                "bomb.jpg: cannot read image (57536x2818 pixels from 261 bytes: more than a "
                "photograph compresses to (damaged header?))");
    }
  }
  EXPECT_LT(std::chrono::steady_clock::now() - started,
            testing::TimeBudget(std::chrono::seconds(2)));  // was seconds

  // A real progressive JPEG (88 × 60) whose header is made to claim 8,800 × 6,000 pixels.
  std::string progressive = testing::ReadBytes(
      testing::SourceDir() + "/tests/fuzz/corpus/image_reader/progressive_88x60.jpg");
  const size_t sof = progressive.find("\xFF\xC2");
  ASSERT_NE(sof, std::string::npos);
  progressive[sof + 5] = '\x17';  // height 6000 = 0x1770
  progressive[sof + 6] = '\x70';
  progressive[sof + 7] = '\x22';  // width 8800 = 0x2260
  progressive[sof + 8] = '\x60';
  EXPECT_EQ(ReadErrorOfBytes(progressive),
            "p.jpg: cannot read image (8800x6000 pixels from " +
                std::to_string(progressive.size()) +
                " bytes: more than a photograph compresses to (damaged header?))");
}

TEST(ImageIo, HugeDimensionsAreRefusedBeforeAllocating) {
  std::string jpeg = testing::ReadBytes(testing::SourceDir() +
                                        "/resources/data/symphony-sample/140106/0005/0784.jpg");
  size_t sof = jpeg.find("\xFF\xC0");
  ASSERT_NE(sof, std::string::npos);
  for (size_t k : {sof + 5, sof + 7}) jpeg[k] = jpeg[k + 1] = '\xFD';  // 65021 x 65021
  const std::string path = TempPath("huge.jpg");
  Spit(path, jpeg);
  EXPECT_EQ(ReadError(path),
            path + ": cannot read image (65021x65021 pixels is more than an image may have)");
  EXPECT_EQ(ReadImageSize(path), cv::Size(65021, 65021));  // the header alone is fine
  std::remove(path.c_str());
}

// DecodeImage (what ReadImage runs on the file's bytes, and the fuzz target on its input):
// the same pixels as from the file, and the same refusals named by the caller's name.
TEST(ImageIo, DecodesFromMemoryAsFromTheFile) {
  const std::string path =
      testing::SourceDir() + "/resources/data/symphony-sample/140106/0005/0784.jpg";
  const std::string jpeg = testing::ReadBytes(path);
  const auto* bytes = reinterpret_cast<const unsigned char*>(jpeg.data());
  for (const ImageMode mode : {ImageMode::kColor, ImageMode::kGray})
    EXPECT_EQ(
        cv::norm(DecodeImage(bytes, jpeg.size(), "mem", mode), ReadImage(path, mode), cv::NORM_INF),
        0.0);
  const std::string png_path = TempPath("mem.png");
  WriteImage(png_path, Pattern(CV_8UC3));
  const std::string png = testing::ReadBytes(png_path);
  EXPECT_EQ(cv::norm(DecodeImage(reinterpret_cast<const unsigned char*>(png.data()), png.size(),
                                 "mem.png"),
                     Pattern(CV_8UC3), cv::NORM_INF),
            0.0);
  std::remove(png_path.c_str());
  try {
    DecodeImage(bytes, 20000, "cut");
    FAIL() << "a truncated JPEG decoded";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "cut: cannot read image (Premature end of JPEG file)");
  }
  EXPECT_THROW(DecodeImage(bytes, 2, "two bytes"), Error);
  EXPECT_THROW(DecodeImage(nullptr, 0, "empty"), Error);
}

}  // namespace
}  // namespace rivage
