// rivage-cli: batch tool for the Rivage pipeline (survey import, simulation, SLAM,
// registration, ...). One subcommand per step; `rivage-cli CMD --help` documents each.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/cli/arg_parser.h"
#include "app/cli/child_program.h"
#include "app/cli/commands.h"

namespace {

// `slam` and `align-eval` are programs of their own next to this one, run in this process's
// place (as git runs its subcommands): Ceres, OpenCV's video module (slam), Qt and QCustomPlot
// (align-eval's plots) and their dependencies then load only for them instead of at every
// start of rivage-cli, where they cost a registration ~15 ms.
int RunSiblingProgram(const char* command, int argc, char** argv) {
  // A fresh argument vector: the program's name, then the arguments after the subcommand.
  std::string program = rivage::cli::SiblingProgram(std::string("rivage-cli-") + command);
  std::vector<char*> args;
  args.push_back(program.data());
  for (int i = 0; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  execv(program.c_str(), args.data());
  std::fprintf(stderr, "rivage-cli: error: cannot run %s: %s\n", program.c_str(),
               std::strerror(errno));
  return rivage::cli::kExitFailure;
}

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int, char**);  // null: the program rivage-cli-NAME beside this one
};

constexpr Command kCommands[] = {
    {"compare", "compare two surveys of a project: align, view set, register each pair, store",
     rivage::cli::RunCompare},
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
     nullptr},  // rivage-cli-slam
    {"align", "coarse alignment of two surveys: the frame of B for each frame of A",
     rivage::cli::RunAlign},
    {"align-eval", "run the alignment methods against a reference; Fig. 9-12 plots and tables",
     nullptr},  // rivage-cli-align-eval
    {"viewset", "select the minimum view set of two aligned surveys (pairs covering the shore)",
     rivage::cli::RunViewSet},
    {"label", "store alignment-quality labels read from stdin, each committed on its own",
     rivage::cli::RunLabel},
    {"annotate", "mark a change on an image of a registered pair (polygon, category, note)",
     rivage::cli::RunAnnotate},
    {"changes", "suggest the changes of a comparison (regions that differ beyond the season)",
     rivage::cli::RunChanges},
    {"export", "write labels, changes (GeoJSON, COCO, crops) and an HTML report of a project",
     rivage::cli::RunExport},
};

void PrintHelp() {
  std::printf(
      "usage: rivage-cli COMMAND [ARGS...]\n\n"
      "Rivage batch tool: aligns and registers lakeshore surveys (Griffith & Pradalier).\n\n"
      "commands:\n");
  for (const Command& c : kCommands) std::printf("  %-12s %s\n", c.name, c.summary);
  std::printf(
      "\n`rivage-cli COMMAND --help` describes a command; `rivage-cli --version` the version.\n"
      "exit codes: 0 ok, 1 done but some input was rejected, 2 usage error,\n"
      "            3 failure (unreadable input, ...), 4 cancelled\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (!std::strcmp(argv[1], "--version") || !std::strcmp(argv[1], "-V"))) {
    std::printf("rivage-cli %s\n", RIVAGE_VERSION);
    return rivage::cli::kExitOk;
  }
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    PrintHelp();
    return argc < 2 ? rivage::cli::kExitUsage : rivage::cli::kExitOk;
  }
  for (const Command& c : kCommands) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    if (c.run == nullptr) return RunSiblingProgram(c.name, argc - 2, argv + 2);
    return rivage::cli::RunGuarded(c.name, c.run, argc - 2, argv + 2);
  }
  std::fprintf(stderr, "rivage-cli: unknown command '%s'\n\n", argv[1]);
  PrintHelp();
  return rivage::cli::kExitUsage;
}
