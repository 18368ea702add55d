#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace rivage::testing {

// Starts a program (no shell), its output to /dev/null; returns its pid, -1 on failure.
inline pid_t Spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  if (FILE* null = std::fopen("/dev/null", "w")) {
    ::dup2(fileno(null), STDOUT_FILENO);
    ::dup2(fileno(null), STDERR_FILENO);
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
