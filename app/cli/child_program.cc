#include "app/cli/child_program.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>

#include "core/util/error.h"

namespace rivage::cli {

std::string SiblingProgram(const std::string& name) {
  char self[PATH_MAX];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (len <= 0) return name;
  const std::string path(self, static_cast<size_t>(len));
  return path.substr(0, path.rfind('/') + 1) + name;
}

int RunChildProgram(const std::string& program, const std::vector<std::string>& args,
                    Feedback* feedback) {
  std::vector<std::string> storage = {program};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw Error("cannot start " + program + ": " + std::strerror(errno));
  if (pid == 0) {
    execv(program.c_str(), argv.data());
    std::fprintf(stderr, "cannot run %s: %s\n", program.c_str(), std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  bool killed = false;
  while (true) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR)
      throw Error("waiting for " + program + ": " + std::strerror(errno));
    if (!killed && feedback && feedback->IsCancelled()) {
      kill(pid, SIGTERM);
      killed = true;
    }
    usleep(100000);
  }
  if (killed) throw Cancelled();
  if (WIFSIGNALED(status))
    throw Error(program + " died of signal " + std::to_string(WTERMSIG(status)));
  const int code = WEXITSTATUS(status);
  if (code == 127) throw Error("cannot run " + program);
  return code;
}

}  // namespace rivage::cli
