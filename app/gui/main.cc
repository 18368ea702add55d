// rivage: the inspection workstation.
//   rivage [SURVEY_OR_PROJECT_DIR] [--screenshot FILE] [--lang fr]
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QLocale>
#include <QTimer>
#include <cstdio>

#include "app/gui/main_window.h"
#include "app/gui/translations.h"
#include "widgets/map/trajectory_map_view.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/vtk/vtk_opengl_widget.h"

int main(int argc, char** argv) {
  rivage::VtkOpenGLWidget::SetDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("Rivage"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));
  QApplication::setOrganizationName(QStringLiteral("Rivage"));

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral("Rivage lakeshore survey inspection workstation"));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("path"),
                               QStringLiteral("survey folder or folder of surveys"),
                               QStringLiteral("[SURVEY_OR_PROJECT_DIR]"));
  QCommandLineOption screenshot(
      QStringLiteral("screenshot"),
      QStringLiteral("render the window to FILE (PNG) once drawn, then exit"),
      QStringLiteral("FILE"));
  QCommandLineOption lang(QStringLiteral("lang"),
                          QStringLiteral("interface language (e.g. fr, en)"),
                          QStringLiteral("LANG"));
  parser.addOption(screenshot);
  parser.addOption(lang);
  parser.process(app);

  rivage::InstallTranslations(app,
                              parser.isSet(lang) ? parser.value(lang) : QLocale::system().name());

  rivage::MainWindow window;
  const QStringList paths = parser.positionalArguments();
  bool opened = true;
  QObject::connect(&window, &rivage::MainWindow::surveysOpened, [&](bool ok) { opened = ok; });
  if (!paths.isEmpty()) window.openPath(QDir(paths.first()).absolutePath());
  window.show();

  if (!parser.isSet(screenshot)) return app.exec();

  // Screenshot mode: wait until the VTK view has drawn, let the other widgets settle, grab.
  const QString file = parser.value(screenshot);
  int exit_code = 0;
  auto* poll = new QTimer(&app);
  int ticks = 0, drawn_ticks = 0;
  QObject::connect(poll, &QTimer::timeout, &app, [&] {
    ++ticks;
    // Drawn, and nothing left loading in the background.
    if (window.mapView()->framesRendered() > 0 && window.tasks()->activeCount() == 0) ++drawn_ticks;
    if (drawn_ticks >= 3) {
      poll->stop();
      const QImage image = window.grab().toImage();
      if (image.isNull() || !image.save(file, "PNG")) {
        std::fprintf(stderr, "rivage: cannot write screenshot %s\n", qPrintable(file));
        exit_code = 3;
      } else {
        std::printf("rivage: wrote %s (%dx%d)\n", qPrintable(file), image.width(), image.height());
      }
      app.exit(exit_code);
    } else if (ticks > 300) {
      std::fprintf(stderr, "rivage: the map view never drew (no OpenGL?); no screenshot written\n");
      app.exit(3);
    }
  });
  poll->start(100);
  const int code = app.exec();
  return code != 0 ? code : (opened ? 0 : 1);
}
