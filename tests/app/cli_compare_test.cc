// rivage-cli compare's command line: usage errors (exit 2) and unreadable projects (exit 3),
// with the message; the comparison itself is tested in tests/core/compare and by
// shared/checks/compare.sh.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_paths.h"

namespace rivage {
namespace {

const std::string kCli = testing::BinaryDir() + "/bin/rivage-cli";

TEST(CliCompare, UsageErrorsExit2) {
  const testing::TempDir dir;
  const std::string p = dir / "p.rivage";
  for (const std::string& args : {std::string(""), p + " 140616",
                                  p + " 140616 140707 --consecutive", p + " --consecutive --all"}) {
    const testing::ProcessResult r = testing::RunProcess(kCli + " compare " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
  }
  const testing::ProcessResult r =
      testing::RunProcess(kCli + " compare " + p + " a b --method nope");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown --method 'nope'"), std::string::npos) << r.output;
}

TEST(CliCompare, MissingProjectExit3WithItsName) {
  const testing::TempDir dir;
  const std::string p = dir / "missing.rivage";
  const testing::ProcessResult r = testing::RunProcess(kCli + " compare " + p + " 140616 140707");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(p), std::string::npos) << r.output;
}

}  // namespace
}  // namespace rivage
