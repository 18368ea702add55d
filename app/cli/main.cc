// rivage-cli: batch tool for the Rivage pipeline (survey import, simulation, SLAM,
// registration, ...). One subcommand per step; `rivage-cli CMD --help` documents each.
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"

namespace {

// `slam` is a program of its own next to this one, run in this process's place (as git runs
// its subcommands): Ceres, OpenCV's video module and their dependencies (some 25 shared
// libraries) then load only for SLAM instead of at every start of rivage-cli, where they
// cost a registration ~15 ms.
int RunSlamProgram(int argc, char** argv) {
  char self[PATH_MAX];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof(self) - 1);
  std::string program = "rivage-cli-slam";
  if (len > 0) {
    const std::string path(self, static_cast<size_t>(len));
    program = path.substr(0, path.rfind('/') + 1) + program;
  }
  // argv[-1] is "slam": it becomes the program's name.
  argv[-1] = program.data();
  execv(program.c_str(), argv - 1);
  std::fprintf(stderr, "rivage-cli slam: error: cannot run %s: %s\n", program.c_str(),
               std::strerror(errno));
  (void)argc;
  return rivage::cli::kExitFailure;
}

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int, char**);
};

constexpr Command kCommands[] = {
    {"info", "import a survey and summarise it (frames, images, flags, problems)",
     rivage::cli::RunInfo},
    {"project", "create a project file from survey folders, or summarise one (create, info)",
     rivage::cli::RunProject},
    {"register", "register image B onto image A with SIFT Flow (flow, warp, cost, report)",
     rivage::cli::RunRegister},
    {"simulate", "simulate lakeshore surveys across the seasons, with ground truth",
     rivage::cli::RunSimulate},
    {"truth-flow", "write the true dense correspondence between two simulated frames (.flo)",
     rivage::cli::RunTruthFlow},
    {"slam", "visual SLAM over a survey: optimised poses, landmarks, shore map, report",
     RunSlamProgram},
    {"viewset", "select the minimum view set of two aligned surveys (pairs covering the shore)",
     rivage::cli::RunViewSet},
};

void PrintHelp() {
  std::printf(
      "usage: rivage-cli COMMAND [ARGS...]\n\n"
      "Rivage batch tool: aligns and registers lakeshore surveys (Griffith & Pradalier).\n\n"
      "commands:\n");
  for (const Command& c : kCommands) std::printf("  %-12s %s\n", c.name, c.summary);
  std::printf(
      "\n`rivage-cli COMMAND --help` describes a command.\n"
      "exit codes: 0 ok, 1 done but some input was rejected, 2 usage error,\n"
      "            3 failure (unreadable input, ...), 4 cancelled\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    PrintHelp();
    return argc < 2 ? rivage::cli::kExitUsage : rivage::cli::kExitOk;
  }
  for (const Command& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    return rivage::cli::RunGuarded(c.name, c.run, argc - 2, argv + 2);
  }
  std::fprintf(stderr, "rivage-cli: unknown command '%s'\n\n", argv[1]);
  PrintHelp();
  return rivage::cli::kExitUsage;
}
