#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>
#include "tests/support/test_paths.h"

namespace rivage::testing {

struct ProcessResult {
  int exit_code = -1;  // 128 + signal when killed by a signal
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, capturing its output (for tests of the command-line tools).
inline ProcessResult RunProcess(const std::string& command) {
  ProcessResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  if (WIFEXITED(status))
    result.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    result.exit_code = 128 + WTERMSIG(status);
  return result;
}

inline std::string BinaryPath(const std::string& name) {
  return testing::BinaryDir() + "/bin/" + name;
}

}  // namespace rivage::testing
