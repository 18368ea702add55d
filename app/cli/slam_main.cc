// rivage-cli-slam: the `rivage-cli slam` command as a program of its own (see main.cc);
// rivage-cli runs it in its place.
#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"

int main(int argc, char** argv) {
  return rivage::cli::RunGuarded("slam", rivage::cli::RunSlam, argc - 1, argv + 1);
}
