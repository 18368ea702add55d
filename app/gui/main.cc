// rivage: the inspection workstation.
//   rivage [PROJECT.rivage | SURVEY_DIR] [--screenshot FILE [--view PANEL] [--compare A B]
//          [--pair K] [--phase 0|1]] [--lang fr]
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QListWidget>
#include <QLocale>
#include <QTimer>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string_view>
#include <thread>

#include "app/gui/comparison_controller.h"
#include "app/gui/main_window.h"
#include "app/gui/translations.h"
#include "widgets/map/trajectory_map_view.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/viewers/flicker_panel.h"
#include "widgets/viewers/flicker_view.h"
#include "widgets/vtk/vtk_opengl_widget.h"

namespace {

int Usage(const QString& message) {
  std::fprintf(stderr, "rivage: %s (see rivage --help)\n", qPrintable(message));
  return 2;
}

bool AsksForHelpOrVersion(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--help" || a == "-h" || a == "--help-all" || a == "--version" || a == "-v")
      return true;
  }
  return false;
}

// Qt aborts inside QApplication when there is no display; say it in our words instead.
bool HasDisplay() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) {
    const char* value = std::getenv(name);
    if (value != nullptr && *value != '\0') return true;
  }
  return false;
}

// Holds the process for a moment after the window system connection is gone. Under xvfb-run
// the X server resets once its last client has left and then signals xvfb-run (SIGUSR1),
// which by then is removing its temporary directory: a signal in the middle of that removal
// makes xvfb-run fail with exit 5 whatever the command returned (measured: the signal came
// 1–5 ms after rivage exited; ~1 run in 10 of the checks' screenshot runs failed so). The
// reset takes ~15 ms, so waiting 100 ms after the disconnect lets it end while xvfb-run is
// still waiting for us. Declared before the application, so destroyed after it.
struct SettleAfterDisconnect {
  bool enabled = false;
  ~SettleAfterDisconnect() {
    if (enabled) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
};

}  // namespace

int main(int argc, char** argv) {
  // --help and --version need no display: they are answered by a QCoreApplication.
  const bool text_only = AsksForHelpOrVersion(argc, argv);
  if (!text_only && !HasDisplay()) {
    std::fprintf(stderr,
                 "rivage: no display (DISPLAY and WAYLAND_DISPLAY are not set); run it on a "
                 "desktop, or headless with scripts/run-headless.sh rivage ... --screenshot "
                 "FILE\n");
    return 3;
  }
  SettleAfterDisconnect settle;
  std::unique_ptr<QCoreApplication> core;
  if (text_only) {
    core = std::make_unique<QCoreApplication>(argc, argv);
  } else {
    rivage::VtkOpenGLWidget::SetDefaultSurfaceFormat();
    core = std::make_unique<QApplication>(argc, argv);
    settle.enabled = true;
  }
  QCoreApplication& app = *core;
  QCoreApplication::setApplicationName(QStringLiteral("Rivage"));
  QCoreApplication::setApplicationVersion(QStringLiteral(RIVAGE_VERSION));
  QCoreApplication::setOrganizationName(QStringLiteral("Rivage"));

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral("Rivage lakeshore survey inspection workstation"));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("path"),
                               QStringLiteral("project file (*.rivage), survey folder or folder of "
                                              "surveys"),
                               QStringLiteral("[PROJECT_OR_SURVEY_DIR]"));
  const QCommandLineOption screenshot(
      QStringLiteral("screenshot"),
      QStringLiteral("render the window to FILE (PNG) once drawn, then exit"),
      QStringLiteral("FILE"));
  const QCommandLineOption view(
      QStringLiteral("view"),
      QStringLiteral("panel to show: map, timeline, flicker, side, matrix, jobs, plots or labels"),
      QStringLiteral("PANEL"));
  const QCommandLineOption compare(
      QStringLiteral("compare"),
      QStringLiteral("show the comparison of survey B onto survey A (ids): --compare A B"),
      QStringLiteral("A"));
  const QCommandLineOption pair(
      QStringLiteral("pair"), QStringLiteral("pair of the comparison to show, from 0 (default 0)"),
      QStringLiteral("K"));
  const QCommandLineOption phase(
      QStringLiteral("phase"),
      QStringLiteral("the flicker's image: 0 the reference, 1 the target (default 0)"),
      QStringLiteral("0|1"));
  const QCommandLineOption lang(QStringLiteral("lang"),
                                QStringLiteral("interface language (e.g. fr, en)"),
                                QStringLiteral("LANG"));
  for (const QCommandLineOption& o : {screenshot, view, compare, pair, phase, lang})
    parser.addOption(o);
  parser.process(app);
  if (text_only) {  // process() answered and exited already, unless the flag came after "--"
    std::fputs(qPrintable(parser.helpText()), stdout);
    return 0;
  }

  // --compare A B: B arrives as the second positional argument.
  QStringList paths = parser.positionalArguments();
  QString compare_a, compare_b;
  if (parser.isSet(compare)) {
    if (paths.size() != 2)
      return Usage(QStringLiteral("--compare needs two survey ids: --compare A B"));
    compare_a = parser.value(compare);
    compare_b = paths.takeLast();
  }
  if (paths.size() > 1) return Usage(QStringLiteral("one project or folder at a time"));
  const QString panel = parser.value(view);
  if (parser.isSet(view) && !rivage::MainWindow::panelNames().contains(panel))
    return Usage(QStringLiteral("unknown --view '%1' (one of %2)")
                     .arg(panel, rivage::MainWindow::panelNames().join(QStringLiteral(", "))));
  bool ok = true;
  const int pair_index = parser.isSet(pair) ? parser.value(pair).toInt(&ok) : 0;
  if (!ok || pair_index < 0) return Usage(QStringLiteral("--pair wants an index from 0"));
  const int phase_index = parser.isSet(phase) ? parser.value(phase).toInt(&ok) : 0;
  if (!ok || (phase_index != 0 && phase_index != 1))
    return Usage(QStringLiteral("--phase wants 0 or 1"));
  if ((parser.isSet(compare) || parser.isSet(pair)) && paths.isEmpty())
    return Usage(QStringLiteral("--compare and --pair need a project"));
  if (parser.isSet(pair) && !parser.isSet(compare))
    return Usage(QStringLiteral("--pair needs --compare A B"));

  rivage::InstallTranslations(app,
                              parser.isSet(lang) ? parser.value(lang) : QLocale::system().name());

  rivage::MainWindow window;
  rivage::ComparisonController* comparisons = window.comparisons();
  rivage::FlickerView* flicker = window.flicker()->view();
  const bool shooting = parser.isSet(screenshot);
  bool opened = true;
  int exit_code = 0;
  QObject::connect(&window, &rivage::MainWindow::surveysOpened, [&](bool success) {
    opened = success;
    // The window lists why; a script (or a screenshot run) reads it on stderr too.
    if (!success)
      for (int i = 0; i < window.problems()->count(); ++i)
        std::fprintf(stderr, "rivage: %s\n", qPrintable(window.problems()->item(i)->text()));
    if (!success || compare_a.isEmpty()) return;
    const QString error = comparisons->showComparison(compare_a, compare_b, pair_index);
    if (!error.isEmpty()) {
      std::fprintf(stderr, "rivage: %s\n", qPrintable(error));
      if (shooting) {
        exit_code = 2;
        app.exit(2);
      }
    }
  });
  // Blink as soon as a pair is on screen (paused for screenshots: the phase is asked for).
  QObject::connect(comparisons, &rivage::ComparisonController::pairShownChanged, flicker, [&] {
    if (shooting) {
      flicker->setPlaying(false);
      flicker->setPhase(phase_index);
    } else if (!flicker->playing()) {
      flicker->setPlaying(true);
    }
  });
  if (!paths.isEmpty()) window.openPath(QDir(paths.first()).absolutePath());
  if (!panel.isEmpty()) window.showPanel(panel);
  window.show();

  if (!shooting) return app.exec();

  // Screenshot mode: wait until the VTK view has drawn, the project is open and the pair
  // asked for is on screen, let the other widgets settle, grab.
  const QString file = parser.value(screenshot);
  auto* poll = new QTimer(&app);
  int ticks = 0, drawn_ticks = 0;
  QObject::connect(poll, &QTimer::timeout, &app, [&] {
    ++ticks;
    const bool ready = window.mapView()->framesRendered() > 0 &&
                       window.tasks()->activeCount() == 0 &&
                       (compare_a.isEmpty() || !opened || comparisons->pairShown());
    if (ready) ++drawn_ticks;
    if (drawn_ticks == 1 && !panel.isEmpty()) window.showPanel(panel);
    if (drawn_ticks >= 3) {
      poll->stop();
      if (!opened && !compare_a.isEmpty()) {
        std::fprintf(stderr, "rivage: cannot open %s; no screenshot written\n",
                     qPrintable(paths.first()));
        app.exit(3);
        return;
      }
      const QImage image = window.grab().toImage();
      if (image.isNull() || !image.save(file, "PNG")) {
        std::fprintf(stderr, "rivage: cannot write screenshot %s\n", qPrintable(file));
        exit_code = 3;
      } else {
        std::printf("rivage: wrote %s (%dx%d)\n", qPrintable(file), image.width(), image.height());
      }
      app.exit(exit_code);
    } else if (ticks > 600) {
      std::fprintf(stderr, "rivage: the window never drew%s; no screenshot written\n",
                   window.mapView()->framesRendered() == 0 ? " (no OpenGL?)" : " the pair");
      app.exit(3);
    }
  });
  poll->start(100);
  const int code = app.exec();
  return code != 0 ? code : (opened ? 0 : 1);
}
