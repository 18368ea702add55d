#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace rivage::testing {

// Starts a program (no shell), its output (stdout and stderr) to `output`; returns its pid, -1
// on failure.
inline pid_t Spawn(const std::vector<std::string>& args, const std::string& output = "/dev/null") {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  if (FILE* out = std::fopen(output.c_str(), "w")) {
    ::dup2(fileno(out), STDOUT_FILENO);
    ::dup2(fileno(out), STDERR_FILENO);
  }
  ::execv(argv[0], argv.data());
  ::_exit(127);
}

// Waits up to `timeout` for the process; its exit code, 128 + signal, or -1 when still running
// (it is then killed).
inline int WaitExit(pid_t pid, std::chrono::milliseconds timeout, double* waited_s = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - start > timeout) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (waited_s)
    *waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
}

}  // namespace rivage::testing
