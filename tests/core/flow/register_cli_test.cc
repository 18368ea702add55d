// rivage-cli register end to end: outputs, the --size contract and clear errors.
#include <sys/wait.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/flow/flo_io.h"
#include "core/util/file.h"
#include "tests/core/flow/test_images.h"

namespace rivage {
namespace {

struct CliRun {
  int code;
  std::string output;
};

CliRun Cli(const std::string& args) {
  // One log per process: ctest runs this file's tests at once, and a shared log mixed them.
  const std::string log =
      ::testing::TempDir() + "/register_cli." + std::to_string(::getpid()) + ".log";
  const std::string cmd =
      std::string(RIVAGE_BINARY_DIR) + "/bin/rivage-cli register " + args + " >" + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  return {WEXITSTATUS(status), std::string((std::istreambuf_iterator<char>(in)), {})};
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(RegisterCli, WritesEveryOutputAtTheRequestedSize) {
  const std::string dir = ::testing::TempDir() + "/register_ok";
  const cv::Mat big = testing::Texture(200, 150, 31);
  cv::imwrite(dir + "_a.png", testing::Crop(big, 10, 10, 150, 110));
  cv::imwrite(dir + "_b.png", testing::Crop(big, 16, 10, 150, 110));
  const CliRun r = Cli(dir + "_a.png " + dir + "_b.png --size 75x55 --quiet --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f :
       {"flow.flo", "warped.png", "cost.png", "consistency.png", "flicker.gif", "report.json"}) {
    EXPECT_TRUE(FileExists(dir + "/" + f)) << f;
  }
  const cv::Mat flow = rivage::flow::ReadFlo(dir + "/flow.flo");
  EXPECT_EQ(flow.size(), cv::Size(75, 55));
  // a(p) = b(p − (6, 0)) at full size: −3 px at half size.
  EXPECT_EQ(flow.at<cv::Vec2f>(27, 37), cv::Vec2f(-3, 0));
  EXPECT_EQ(cv::imread(dir + "/warped.png").size(), cv::Size(75, 55));
  const std::string report = Slurp(dir + "/report.json");
  for (const char* key :
       {"\"energy\"", "\"time_s\"", "\"consistency\"", "\"width\": 75", "\"height\": 55"}) {
    EXPECT_NE(report.find(key), std::string::npos) << key << " in " << report;
  }
}

TEST(RegisterCli, ClearErrors) {
  const std::string dir = ::testing::TempDir() + "/register_bad";
  std::ofstream(dir + "_bad.jpg") << "not an image";
  cv::imwrite(dir + "_a.png", testing::Texture(64, 48, 32));
  cv::imwrite(dir + "_small.png", testing::Texture(60, 48, 33));
  CliRun r = Cli(dir + "_bad.jpg " + dir + "_a.png --out " + dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.output.find("register_bad_bad.jpg"), std::string::npos) << r.output;
  r = Cli(dir + "_a.png " + dir + "_missing.png --out " + dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.output.find("register_bad_missing.png"), std::string::npos) << r.output;
  r = Cli(dir + "_a.png " + dir + "_small.png --out " + dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.output.find("--size"), std::string::npos) << r.output;
  r = Cli(dir + "_a.png " + dir + "_a.png --size 12 --out " + dir);
  EXPECT_EQ(r.code, 2);  // a bad option value is a usage error
  EXPECT_NE(r.output.find("WxH"), std::string::npos) << r.output;
  r = Cli(dir + "_a.png " + dir + "_a.png --mask " + dir + "_small.png --out " + dir);
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.output.find("register_bad_small.png"), std::string::npos) << r.output;
  r = Cli(dir + "_a.png " + dir + "_a.png");
  EXPECT_EQ(r.code, 2);
}

}  // namespace
}  // namespace rivage
