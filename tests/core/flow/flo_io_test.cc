#include "core/flow/flo_io.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "core/util/error.h"

namespace rivage {
namespace {

std::string TempPath(const std::string& name) { return ::testing::TempDir() + "/" + name; }

TEST(FloIo, RoundTripIsBitExact) {
  cv::Mat flow(7, 11, CV_32FC2);
  cv::randu(flow, -50.0f, 50.0f);
  flow.at<cv::Vec2f>(3, 4) = cv::Vec2f(1e10f, -0.125f);  // large "unknown" values survive
  const std::string path = TempPath("round_trip.flo");
  flow::WriteFlo(path, flow);
  const cv::Mat back = flow::ReadFlo(path);
  ASSERT_EQ(back.size(), flow.size());
  ASSERT_EQ(back.type(), CV_32FC2);
  EXPECT_EQ(cv::norm(back, flow, cv::NORM_INF), 0.0);
  // Header as the Middlebury spec defines it: "PIEH" magic, width, height.
  std::ifstream in(path, std::ios::binary);
  char head[12];
  in.read(head, 12);
  EXPECT_EQ(std::string(head, 4), "PIEH");
  int32_t w, h;
  std::memcpy(&w, head + 4, 4);
  std::memcpy(&h, head + 8, 4);
  EXPECT_EQ(w, 11);
  EXPECT_EQ(h, 7);
  in.seekg(0, std::ios::end);
  EXPECT_EQ(static_cast<long>(in.tellg()), 12 + 7 * 11 * 8);
}

// The simulator's truth flows mark invisible points with NaN; they must survive the file.
TEST(FloIo, RoundTripKeepsNaN) {
  cv::Mat flow(3, 5, CV_32FC2, cv::Scalar(1.5f, -2.25f));
  flow.at<cv::Vec2f>(1, 2) = cv::Vec2f(NAN, NAN);
  const std::string path = TempPath("nan.flo");
  flow::WriteFlo(path, flow);
  const cv::Mat back = flow::ReadFlo(path);
  ASSERT_EQ(back.size(), flow.size());
  EXPECT_TRUE(std::isnan(back.at<cv::Vec2f>(1, 2)[0]));
  EXPECT_TRUE(std::isnan(back.at<cv::Vec2f>(1, 2)[1]));
  EXPECT_FLOAT_EQ(back.at<cv::Vec2f>(2, 4)[1], -2.25f);
}

TEST(FloIo, ErrorsNameTheFile) {
  const std::string missing = TempPath("no_such.flo");
  try {
    flow::ReadFlo(missing);
    FAIL() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such.flo"), std::string::npos) << e.what();
  }
  const std::string bad = TempPath("bad_magic.flo");
  std::ofstream(bad, std::ios::binary) << "not a flow file at all";
  try {
    flow::ReadFlo(bad);
    FAIL() << "no error for a bad magic number";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad_magic.flo"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("magic"), std::string::npos);
  }
  // A valid header followed by too little data.
  cv::Mat flow(4, 4, CV_32FC2, cv::Scalar(1, 2));
  const std::string cut = TempPath("truncated.flo");
  flow::WriteFlo(cut, flow);
  std::string bytes;
  {
    std::ifstream in(cut, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(cut, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 9);
  EXPECT_THROW(flow::ReadFlo(cut), Error);
  EXPECT_THROW(flow::WriteFlo(TempPath("x.flo"), cv::Mat(3, 3, CV_32F)), Error);
}

// The stream reader (what the file reader and the fuzz target use) on bytes in memory: the
// same flow back; a header claiming more than the bytes hold is refused with the size, also
// from a stream that cannot seek (read first, then refused).
TEST(FloIo, ReadsFromMemoryAndRefusesAShortStream) {
  cv::Mat flow(5, 6, CV_32FC2);
  cv::randu(flow, -9.0f, 9.0f);
  const std::string path = TempPath("memory.flo");
  rivage::flow::WriteFlo(path, flow);
  std::ifstream file(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), {});
  std::istringstream in(bytes);
  const cv::Mat back = rivage::flow::ReadFlo(in, "memory");
  EXPECT_EQ(cv::norm(back, flow, cv::NORM_INF), 0.0);

  std::string huge = bytes.substr(0, 4);
  const int32_t side = 16384;  // 2 GiB of vectors claimed, 8 bytes given
  huge.append(reinterpret_cast<const char*>(&side), 4)
      .append(reinterpret_cast<const char*>(&side), 4);
  huge.append(8, '\0');
  std::istringstream short_in(huge);
  try {
    rivage::flow::ReadFlo(short_in, "claims.flo");
    FAIL() << "no error for a header larger than the data";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "claims.flo: truncated .flo data (expected 16384x16384 vectors)");
  }
  struct NoSeek : std::stringbuf {
    using std::stringbuf::stringbuf;
    pos_type seekoff(off_type, std::ios_base::seekdir, std::ios_base::openmode) override {
      return pos_type(off_type(-1));
    }
  };
  NoSeek buffer(bytes.substr(0, bytes.size() - 1));
  std::istream pipe(&buffer);
  EXPECT_THROW(rivage::flow::ReadFlo(pipe, "pipe"), Error);
}

}  // namespace
}  // namespace rivage
