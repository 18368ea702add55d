#pragma once

// Each subcommand of rivage-cli: argv holds the arguments after the subcommand's name.
// Returns a process exit code (app/cli/arg_parser.h).
namespace rivage::cli {

int RunAlign(int argc, char** argv);
int RunAlignEval(int argc, char** argv);
int RunCompare(int argc, char** argv);
int RunInfo(int argc, char** argv);
int RunProject(int argc, char** argv);
int RunRegister(int argc, char** argv);
int RunSimulate(int argc, char** argv);
int RunTruthFlow(int argc, char** argv);
int RunSlam(int argc, char** argv);
int RunViewSet(int argc, char** argv);
int RunLabel(int argc, char** argv);
int RunAnnotate(int argc, char** argv);
int RunChanges(int argc, char** argv);
int RunExport(int argc, char** argv);

}  // namespace rivage::cli
