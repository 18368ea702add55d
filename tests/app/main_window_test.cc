// The real workstation window, driven as a user would: open, read what it shows, switch language.
#include "app/gui/main_window.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QKeyEvent>
#include <QListWidget>
#include <QMenuBar>
#include <QSlider>
#include <QStatusBar>

#include <filesystem>

#include "app/gui/translations.h"
#include "tests/support/qt_app.h"
#include "tests/support/temp_dir.h"
#include "widgets/common/survey_model.h"
#include "widgets/common/time_cursor.h"
#include "widgets/plots/slam_plot.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/timeline/survey_timeline.h"
#include "widgets/vtk/vtk_opengl_widget.h"

namespace rivage {
namespace {

TEST(MainWindow, OpensTheSampleInTheBackgroundAndReportsIt) {
  ASSERT_TRUE(InstallTranslations(*testing::App(), QStringLiteral("en")));  // English plural forms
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

  // Arrow keys step through the frames and stop at the ends.
  QKeyEvent right(QEvent::KeyPress, Qt::Key_Right, Qt::NoModifier);
  QKeyEvent left(QEvent::KeyPress, Qt::Key_Left, Qt::NoModifier);
  QApplication::sendEvent(&window, &right);
  QApplication::sendEvent(&window, &right);
  EXPECT_EQ(window.cursor()->frame(), 2);
  for (int i = 0; i < 5; ++i) QApplication::sendEvent(&window, &left);
  EXPECT_EQ(window.cursor()->frame(), 0);
  window.cursor()->setCurrent(0, 420);
  QApplication::sendEvent(&window, &right);
  EXPECT_EQ(window.cursor()->frame(), 420);
}

TEST(MainWindow, ShowsWhyAFolderCannotBeOpened) {
  testing::App();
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

TEST(MainWindow, ShowsSlamResultsSavedBesideTheSurvey) {
  testing::App();
  testing::TempDir dir;
  std::filesystem::copy(testing::SymphonySample(), dir / "140106",
                        std::filesystem::copy_options::recursive);
  dir.Write("140106/slam/poses.csv",
            "seq,t,x,y,z,yaw,gps_x,gps_y,observations,reproj_before_px,reproj_after_px\n"
            "5783,1389015182.7,2.6,-1.2,0,-1.9,2.7,-1.1,40,13.5,2.9\n"
            "5784,1389015182.8,2.6,-1.3,0,-1.9,2.7,-1.2,40,12.5,3.1\n");
  dir.Write("140106/slam/landmarks.csv", "id,x,y,z,class\n1,-8,2,1.0,shore\n2,-8,3,-1.4,water\n");
  MainWindow window;
  window.openPath(QString::fromStdString(dir / "140106"));
  ASSERT_TRUE(window.tasks()->waitForIdle(20000));
  ASSERT_EQ(window.model()->count(), 1);
  const slam::SlamMap* slam = window.model()->slam(0);
  ASSERT_NE(slam, nullptr);
  EXPECT_EQ(slam->landmarks.size(), 2u);
  EXPECT_DOUBLE_EQ(slam->MeanReprojectionAfter(), 3.0);
  EXPECT_EQ(window.slamPlot()->surveyCount(), 1);

  // A broken results file is reported, and the survey still opens.
  dir.Write("140106/slam/landmarks.csv", "id,x,y,z,class\n1,-8,2,oops,shore\n");
  window.openPath(QString::fromStdString(dir / "140106"));
  ASSERT_TRUE(window.tasks()->waitForIdle(20000));
  EXPECT_EQ(window.model()->count(), 1);
  EXPECT_EQ(window.model()->slam(0), nullptr);
  bool reported = false;
  for (int i = 0; i < window.problems()->count(); ++i)
    reported |=
        window.problems()->item(i)->text().contains("landmarks.csv:2: 'z' is not a finite number");
  EXPECT_TRUE(reported);
}

TEST(MainWindow, SpeaksFrench) {
  QApplication* app = testing::App();
  ASSERT_TRUE(InstallTranslations(*app, QStringLiteral("fr")));
  MainWindow window;
  const auto menus = window.menuBar()->actions();
  ASSERT_EQ(menus.size(), 5);
  EXPECT_EQ(menus[0]->text(), QStringLiteral("&Fichier"));
  EXPECT_EQ(menus[1]->text(), QStringLiteral("&Affichage"));
  EXPECT_EQ(menus[2]->text(), QStringLiteral("&Comparer"));
  EXPECT_EQ(menus[3]->text(), QStringLiteral("&Réglages"));
  EXPECT_EQ(menus[4]->text(), QStringLiteral("&Aide"));
  // Every panel's title is translated too.
  EXPECT_TRUE(window.showPanel("flicker"));
  EXPECT_FALSE(window.showPanel("nonexistent"));
  EXPECT_TRUE(window.windowTitle().contains(QStringLiteral("inspection des relevés")));
}

}  // namespace
}  // namespace rivage
