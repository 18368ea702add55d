// The real workstation window, driven as a user would: open, read what it shows, switch language.
#include "app/gui/main_window.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QListWidget>
#include <QMenuBar>
#include <QSlider>
#include <QStatusBar>

#include "app/gui/translations.h"
#include "tests/support/temp_dir.h"
#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/timeline/survey_timeline.h"
#include "widgets/vtk/vtk_opengl_widget.h"

namespace rivage {
namespace {

QApplication* App() {
  static std::unique_ptr<QApplication> app = [] {
    VtkOpenGLWidget::SetDefaultSurfaceFormat();
    static int argc = 1;
    static char name[] = "main_window_test";
    static char* argv[] = {name, nullptr};
    return std::make_unique<QApplication>(argc, argv);
  }();
  return app.get();
}

TEST(MainWindow, OpensTheSampleInTheBackgroundAndReportsIt) {
  ASSERT_TRUE(InstallTranslations(*App(), QStringLiteral("en")));  // English plural forms
  MainWindow window;
  bool opened = false;
  QObject::connect(&window, &MainWindow::surveysOpened, [&](bool ok) { opened = ok; });
  window.openPath(QString::fromStdString(testing::SymphonySample()));
  ASSERT_TRUE(window.tasks()->waitForIdle(20000));
  EXPECT_TRUE(opened);
  ASSERT_EQ(window.model()->count(), 1);
  EXPECT_EQ(window.cursor()->survey(), 0);
  EXPECT_EQ(window.cursor()->frame(), 0);
  EXPECT_EQ(window.timeline()->slider()->maximum(), 420);
  const QString status = window.statusBar()->currentMessage();
  EXPECT_TRUE(status.contains("1 survey")) << status.toStdString();
  EXPECT_TRUE(status.contains("421 frames")) << status.toStdString();
  ASSERT_EQ(window.problems()->count(), 1);
  EXPECT_TRUE(window.problems()->item(0)->text().contains("414 of 421 images are missing"));
}

TEST(MainWindow, ShowsWhyAFolderCannotBeOpened) {
  App();
  testing::TempDir dir;
  MainWindow window;
  bool opened = true;
  QObject::connect(&window, &MainWindow::surveysOpened, [&](bool ok) { opened = ok; });
  window.openPath(QString::fromStdString(dir.path()));
  ASSERT_TRUE(window.tasks()->waitForIdle(20000));
  EXPECT_FALSE(opened);
  ASSERT_EQ(window.problems()->count(), 1);
  EXPECT_TRUE(window.problems()->item(0)->text().contains("no survey here"));
  EXPECT_EQ(window.model()->count(), 0);
}

TEST(MainWindow, SpeaksFrench) {
  QApplication* app = App();
  ASSERT_TRUE(InstallTranslations(*app, QStringLiteral("fr")));
  MainWindow window;
  const auto menus = window.menuBar()->actions();
  ASSERT_GE(menus.size(), 3);
  EXPECT_EQ(menus[0]->text(), QStringLiteral("&Fichier"));
  EXPECT_EQ(menus[1]->text(), QStringLiteral("&Affichage"));
  EXPECT_EQ(menus[2]->text(), QStringLiteral("&Aide"));
  EXPECT_TRUE(window.windowTitle().contains(QStringLiteral("inspection des relevés")));
}

}  // namespace
}  // namespace rivage
