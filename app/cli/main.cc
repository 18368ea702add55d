// rivage-cli: batch tool for the Rivage pipeline (survey import, simulation, SLAM,
// registration, ...). One subcommand per step; `rivage-cli CMD --help` documents each.
#include <cstdio>
#include <cstring>
#include <exception>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "core/util/error.h"

namespace {

struct Command {
  const char* name;
  const char* summary;
  int (*run)(int, char**);
};

constexpr Command kCommands[] = {
    {"info", "import a survey and summarise it (frames, images, flags, problems)", rivage::cli::RunInfo},
    {"register", "register image B onto image A with SIFT Flow (flow, warp, cost, report)", rivage::cli::RunRegister},
    {"simulate", "simulate lakeshore surveys across the seasons, with ground truth", rivage::cli::RunSimulate},
    {"truth-flow", "write the true dense correspondence between two simulated frames (.flo)", rivage::cli::RunTruthFlow},
    {"slam", "visual SLAM over a survey: optimised poses, landmarks, shore map, report", rivage::cli::RunSlam},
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
    try {
      return c.run(argc - 2, argv + 2);
    } catch (const rivage::Cancelled&) {
      std::fprintf(stderr, "rivage-cli %s: cancelled\n", c.name);
      return rivage::cli::kExitCancelled;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rivage-cli %s: error: %s\n", c.name, e.what());
      return rivage::cli::kExitFailure;
    }
  }
  std::fprintf(stderr, "rivage-cli: unknown command '%s'\n\n", argv[1]);
  PrintHelp();
  return rivage::cli::kExitUsage;
}
