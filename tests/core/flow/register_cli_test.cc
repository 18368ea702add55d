// rivage-cli register end to end: outputs, the --size contract and clear errors.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/flow/flo_io.h"
#include "core/flow/flow_tools.h"
#include "core/util/file.h"
#include "tests/core/flow/test_images.h"
#include "tests/support/test_paths.h"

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
      testing::BinaryDir() + "/bin/rivage-cli register " + args + " >" + log + " 2>&1";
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
  const cv::Mat flow = flow::ReadFlo(dir + "/flow.flo");
  EXPECT_EQ(flow.size(), cv::Size(75, 55));
  // a(p) = b(p − (6, 0)) at full size: −3 px at half size.
  EXPECT_EQ(flow.at<cv::Vec2f>(27, 37), cv::Vec2f(-3, 0));
  EXPECT_EQ(cv::imread(dir + "/warped.png").size(), cv::Size(75, 55));
  const std::string report = Slurp(dir + "/report.json");
  for (const char* key : {"\"energy\"", "\"time_s\"", "\"fresh_pages\"", "\"consistency\"",
                          "\"width\": 75", "\"height\": 55"}) {
    EXPECT_NE(report.find(key), std::string::npos) << key << " in " << report;
  }
}

// What register writes, each file against its own truth: warped.png is B warped by the
// written flow, consistency.png agrees with the report's fraction, cost.png is dark where
// the match is exact and bright where B hides what A shows, and a
// full-size --mask is resized to --size (the same flow as the mask given at that size).
TEST(RegisterCli, OutputsAreWhatTheFlowSays) {
  const std::string dir = ::testing::TempDir() + "/register_what";
  const cv::Mat big = testing::Texture(200, 150, 41);
  const cv::Mat a = testing::Crop(big, 10, 10, 160, 120);
  cv::Mat b = testing::Crop(big, 2, 10, 160, 120);  // a(p) = b(p + (8, 0)): (4, 0) at half size
  // Something moved in front: B's block [80, 120) shows what A has at [64, 104) (so the
  // backward flow there is (-16, 0)) and hides what A's pixels [72, 112) saw.
  a(cv::Rect(64, 40, 40, 40)).copyTo(b(cv::Rect(80, 40, 40, 40)));
  cv::imwrite(dir + "_a.png", a);
  cv::imwrite(dir + "_b.png", b);
  cv::Mat mask = cv::Mat::zeros(a.size(), CV_8U);
  mask(cv::Rect(0, 60, 160, 60)).setTo(255);
  cv::imwrite(dir + "_mask.png", mask);
  cv::Mat half_mask;
  cv::resize(mask, half_mask, cv::Size(80, 60), 0, 0, cv::INTER_NEAREST);
  cv::imwrite(dir + "_mask_half.png", half_mask);
  const std::string common = dir + "_a.png " + dir + "_b.png --size 80x60 --quiet ";
  CliRun r = Cli(common + "--mask " + dir + "_mask.png --out " + dir);
  ASSERT_EQ(r.code, 0) << r.output;
  const cv::Mat flow = flow::ReadFlo(dir + "/flow.flo");
  ASSERT_EQ(flow.size(), cv::Size(80, 60));

  // warped.png: B at --size, warped by flow.flo.
  const cv::Mat b_small = flow::ResizeArea(cv::imread(dir + "_b.png", cv::IMREAD_COLOR), 80, 60);
  cv::Mat diff;
  cv::absdiff(cv::imread(dir + "/warped.png", cv::IMREAD_COLOR), flow::WarpByFlow(b_small, flow),
              diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);

  // consistency.png: 0/255 only, keeps the clear part (rejection itself is checked exactly in
  // sift_flow_test); its share of 255 among pixels matched inside B is the report's
  // "consistency".
  const cv::Mat consistency = cv::imread(dir + "/consistency.png", cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(consistency.size(), flow.size());
  int zero_or_full = 0, inside = 0, good = 0;
  for (int y = 0; y < flow.rows; ++y)
    for (int x = 0; x < flow.cols; ++x) {
      const uint8_t c = consistency.at<uint8_t>(y, x);
      zero_or_full += c == 0 || c == 255;
      const cv::Vec2f f = flow.at<cv::Vec2f>(y, x);
      const int qx = static_cast<int>(std::lround(x + f[0]));
      const int qy = static_cast<int>(std::lround(y + f[1]));
      if (qx < 0 || qy < 0 || qx >= flow.cols || qy >= flow.rows) continue;
      ++inside;
      good += c == 255;
    }
  EXPECT_EQ(zero_or_full, static_cast<int>(flow.total()));
  const cv::Rect occluded(38, 22, 14, 16), clear(4, 4, 28, 12);  // at half size: A's [36, 56)
  EXPECT_GT(cv::countNonZero(consistency(clear)), clear.area() * 9 / 10);
  const std::string report = Slurp(dir + "/report.json");
  const size_t at = report.find("\"consistency\": ");
  ASSERT_NE(at, std::string::npos) << report;
  EXPECT_NEAR(std::stod(report.substr(at + 15)), static_cast<double>(good) / inside, 1e-4);
  EXPECT_NE(report.find("_mask.png"), std::string::npos) << "the report names the mask";

  // cost.png: the exact match is darker than the occlusion.
  const cv::Mat cost = cv::imread(dir + "/cost.png", cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(cost.size(), flow.size());
  EXPECT_LT(cv::mean(cost(clear))[0] + 20, cv::mean(cost(occluded))[0]);

  // The full-size mask was resized to --size: the same flow as with the mask at that size.
  r = Cli(common + "--mask " + dir + "_mask_half.png --out " + dir + "_h");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(Slurp(dir + "_h/flow.flo"), Slurp(dir + "/flow.flo"));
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
  r = Cli(dir + "_a.png " + dir + "_a.png --descriptor sift --out " + dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("option --descriptor: 'sift' is neither lowe nor release"),
            std::string::npos)
      << r.output;
  r = Cli(dir + "_a.png " + dir + "_a.png");
  EXPECT_EQ(r.code, 2);
}

// Writes DIR_a.png and DIR_b.png, 80 x 60 crops of one texture at (10, 10) and (bx, by), and
// returns register's arguments for them, forward flow only, up to the output folder's suffix.
std::string ShiftedPair(const std::string& dir, uint64_t seed, int bx, int by) {
  const cv::Mat big = testing::Texture(120, 90, seed);
  cv::imwrite(dir + "_a.png", testing::Crop(big, 10, 10, 80, 60));
  cv::imwrite(dir + "_b.png", testing::Crop(big, bx, by, 80, 60));
  return dir + "_a.png " + dir + "_b.png --quiet --no-consistency --out " + dir;
}

// The model's parts one by one make --release-model's flow; one part alone makes another.
TEST(RegisterCli, ModelPartsAddUpToTheReleaseModel) {
  const std::string dir = ::testing::TempDir() + "/register_parts";
  const std::string pair = ShiftedPair(dir, 41, 14, 8);
  ASSERT_EQ(Cli(pair + "_r --release-model").code, 0);
  ASSERT_EQ(Cli(pair + "_p --descriptor release --pyramid release --outside-cost release "
                       "--levels 4")
                .code,
            0);
  ASSERT_EQ(Cli(pair + "_d --descriptor lowe").code, 0);
  ASSERT_EQ(Cli(pair + "_l").code, 0);
  EXPECT_EQ(Slurp(dir + "_p/flow.flo"), Slurp(dir + "_r/flow.flo"));
  // The descriptor alone changes the energy's definition (the default is the release's).
  auto energy = [&](const std::string& run) {
    const std::string report = Slurp(dir + run + "/report.json");
    const size_t at = report.find("\"energy\":");
    return at == std::string::npos ? -1.0 : std::stod(report.substr(at + 9));
  };
  EXPECT_GT(energy("_d"), 0.0);
  EXPECT_GT(energy("_l"), 0.0);
  EXPECT_NE(energy("_d"), energy("_l"));
}

// The default is the combined model (the release's descriptor and pyramid on five levels);
// the previous default stays reachable by its three options, and --release-model brings the
// release's four levels unless --levels is given. report.json says which model ran.
TEST(RegisterCli, DefaultIsTheCombinedModelAndThePreviousOneStaysReachable) {
  const std::string dir = ::testing::TempDir() + "/register_model";
  const std::string pair = ShiftedPair(dir, 43, 13, 9);
  ASSERT_EQ(Cli(pair + "_default").code, 0);
  ASSERT_EQ(Cli(pair + "_combined --descriptor release --pyramid release --levels 5").code, 0);
  ASSERT_EQ(Cli(pair + "_previous --descriptor lowe --pyramid decimate --levels 4").code, 0);
  ASSERT_EQ(Cli(pair + "_release --release-model").code, 0);
  ASSERT_EQ(Cli(pair + "_release5 --release-model --levels 5").code, 0);
  // The text of report.json's first "key": value.
  auto value = [&](const std::string& run, const std::string& key) {
    const std::string report = Slurp(dir + run + "/report.json");
    const size_t at = report.find("\"" + key + "\": ");
    if (at == std::string::npos) return std::string("?");
    const size_t from = at + key.size() + 4;
    return report.substr(from, report.find_first_of(",\n", from) - from);
  };
  auto model = [&](const std::string& run) {
    return value(run, "descriptor") + " " + value(run, "pyramid") + " " +
           value(run, "pyramid_levels");
  };
  EXPECT_EQ(model("_default"), "\"release\" \"release\" 5");
  EXPECT_EQ(model("_combined"), model("_default"));
  EXPECT_EQ(Slurp(dir + "_combined/flow.flo"), Slurp(dir + "_default/flow.flo"));
  EXPECT_EQ(value("_combined", "energy"), value("_default", "energy"));
  EXPECT_EQ(model("_previous"), "\"lowe\" \"decimate\" 4");
  EXPECT_NE(value("_previous", "energy"), value("_default", "energy"));
  EXPECT_EQ(model("_release"), "\"release\" \"release\" 4");
  EXPECT_EQ(model("_release5"), "\"release\" \"release\" 5");
}

}  // namespace
}  // namespace rivage
