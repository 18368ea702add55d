#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include "tests/support/test_paths.h"

namespace rivage::testing {

// Test data made once per build of a test binary, not once per test: ctest runs every test
// of a binary as its own process, and the simulated surveys several suites start from took
// most of the suite's time (96 % of AlignSurveysTest's under ASan + UBSan, each of its ten
// processes simulating the same pair). `make(dir)` fills an empty folder; the folder is then
// kept under the build tree, keyed by the test binary's modification time (a rebuilt binary,
// e.g. after a simulator change, makes it afresh) and shared by concurrent tests through a
// file lock. Tests must not write into it: copy it first (CopySharedTestData).
inline std::string SharedTestData(const std::string& name,
                                  const std::function<void(const std::string&)>& make) {
  namespace fs = std::filesystem;
  struct stat exe = {};
  if (::stat("/proc/self/exe", &exe) != 0) throw std::runtime_error("cannot stat the test binary");
  const std::string binary = fs::read_symlink("/proc/self/exe").filename().string();
  const fs::path root = fs::path(testing::BinaryDir()) / "test-data";
  fs::create_directories(root);
  const std::string prefix = binary + "-" + name + "-";
  const fs::path dir = root / (prefix + std::to_string(exe.st_mtim.tv_sec) + "." +
                               std::to_string(exe.st_mtim.tv_nsec));
  const std::string lock_path = (root / (binary + "-" + name + ".lock")).string();
  const int lock = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock < 0 || ::flock(lock, LOCK_EX) != 0) throw std::runtime_error("cannot lock " + lock_path);
  try {
    if (!fs::exists(dir / ".complete")) {
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(root))  // older builds' copies, a torn one
        if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(e.path(), ec);
      fs::create_directories(dir);
      make(dir.string());
      std::ofstream(dir / ".complete") << "made\n";
    }
  } catch (...) {
    ::close(lock);  // releases the lock
    throw;
  }
  ::close(lock);
  return dir.string();
}

// A private copy of shared test data (everything but its completion marker) in `to`.
inline void CopySharedTestData(const std::string& from, const std::string& to) {
  namespace fs = std::filesystem;
  fs::copy(from, to, fs::copy_options::recursive);
  fs::remove(fs::path(to) / ".complete");
}

}  // namespace rivage::testing
