#include "core/sim/flo_io.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/util/error.h"
#include "core/util/file.h"
#include "tests/core/sim/sim_test_util.h"

namespace rivage::sim {
namespace {

TEST(FloIo, RoundTripKeepsNaN) {
  const std::string path = JoinPath(testing::MakeTempDir(), "a.flo");
  cv::Mat flow(3, 5, CV_32FC2, cv::Scalar(1.5f, -2.25f));
  flow.at<cv::Vec2f>(1, 2) = cv::Vec2f(NAN, NAN);
  WriteFlo(path, flow);
  EXPECT_EQ(ReadTextFile(path).size(), 12u + 3 * 5 * 8);
  const cv::Mat back = ReadFlo(path);
  ASSERT_EQ(back.rows, 3);
  ASSERT_EQ(back.cols, 5);
  EXPECT_TRUE(std::isnan(back.at<cv::Vec2f>(1, 2)[0]));
  EXPECT_FLOAT_EQ(back.at<cv::Vec2f>(2, 4)[1], -2.25f);
}

TEST(FloIo, RejectsBadFiles) {
  const std::string dir = testing::MakeTempDir();
  const std::string bad = JoinPath(dir, "bad.flo");
  WriteTextFile(bad, "not a flow file at all");
  try {
    ReadFlo(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.flo: not a Middlebury"), std::string::npos)
        << e.what();
  }
  const std::string cut = JoinPath(dir, "cut.flo");
  WriteFlo(cut, cv::Mat(4, 4, CV_32FC2, cv::Scalar(0, 0)));
  WriteTextFile(cut, ReadTextFile(cut).substr(0, 40));
  try {
    ReadFlo(cut);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rivage::sim
