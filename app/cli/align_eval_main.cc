// rivage-cli-align-eval: `rivage-cli align-eval` runs this program (app/cli/main.cc), so Qt
// and QCustomPlot load only for its plots.
#include <QApplication>
#include <cstdlib>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"

int main(int argc, char** argv) {
  // QCustomPlot draws through a QApplication; the offscreen platform needs no display. It
  // lives for the whole program: Qt must not be torn down by static destructors.
  setenv("QT_QPA_PLATFORM", "offscreen", 0);
  int qt_argc = 1;
  QApplication app(qt_argc, argv);
  return rivage::cli::RunGuarded("align-eval", rivage::cli::RunAlignEval, argc - 1, argv + 1);
}
