// rivage-cli keeps its start-up light: SLAM runs as a sibling program, OpenCV's own flows
// load from a plugin only for register --bench and PROJ only for export's GeoJSON
// (docs/architecture.md).
#include <gtest/gtest.h>

#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"

namespace rivage {
namespace {

using testing::BinaryPath;
using testing::RunProcess;

std::string Cli() { return BinaryPath("rivage-cli"); }

TEST(CliStartup, RivageCliLinksNeitherCeresNorOpenCvVideoNorOptflowNorProj) {
  const auto r = RunProcess("ldd " + Cli());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_NE(r.output.find("libopencv_core"), std::string::npos) << r.output;
  for (const char* lib : {"libceres.so", "libopencv_video.so", "libopencv_optflow.so",
                          "libopencv_dnn.so", "libproj.so", "libcurl", "libgnutls"})
    EXPECT_EQ(r.output.find(lib), std::string::npos) << lib << " loads at every start";
}

TEST(CliStartup, RegisterBenchTimesOpenCvFlowsThroughThePlugin) {
  testing::TempDir dir;
  const std::string a = testing::SymphonySample() + "/0005/0783.jpg",
                    b = testing::SymphonySample() + "/0005/0784.jpg";
  const auto r = RunProcess(Cli() + " register " + a + " " + b +
                            " --size 64x48 --bench --runs 1 --out " + (dir / "r"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* row :
       {"\nrivage-siftflow ", "\nopencv-dis-medium ", "\nopencv-farneback ", "\nopencv-deepflow "})
    EXPECT_NE(r.output.find(row), std::string::npos) << row << " missing:\n" << r.output;
  EXPECT_EQ(r.output.find("left out"), std::string::npos) << r.output;
}

// `slam` runs rivage-cli-slam in rivage-cli's place, with the arguments after the command.
TEST(CliStartup, SlamRunsTheSiblingProgramWithItsArguments) {
  auto r = RunProcess(Cli() + " slam --help");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("slam SURVEY_DIR"), std::string::npos) << r.output;
  r = RunProcess(Cli() + " slam /nonexistent/survey --out /nonexistent/out");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("/nonexistent/survey"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace rivage
