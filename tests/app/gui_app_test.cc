// The workstation as a user starts it: `rivage DIR --screenshot FILE` must show the imported
// trajectory (pixels of the first survey's colour on the map) and the frame image.
#include <gtest/gtest.h>

#include <QColor>
#include <QImage>
#include <QSet>
#include <cstdlib>

#include "tests/support/run_process.h"
#include "tests/support/temp_dir.h"
#include "tests/support/time_budget.h"

namespace rivage {
namespace {

using testing::BinaryPath;
using testing::RunProcess;

// The workstation's command line. Under the sanitizers its process runs without the leak check
// at exit: when QApplication closes the X display, Mesa unloads its GL driver, and LeakSanitizer
// then reports the driver's last allocations (112 bytes) from an unknown module that no
// suppression can name. The in-process GUI tests (one QApplication that is never destroyed)
// keep the leak check.
std::string Rivage() {
  const std::string binary = BinaryPath("rivage");
  if (!testing::kSanitized) return binary;
  const char* options = std::getenv("ASAN_OPTIONS");
  return "ASAN_OPTIONS='" + std::string(options != nullptr ? options : "") + ":detect_leaks=0' " +
         binary;
}
using testing::TempDir;

int CountNear(const QImage& image, const QRect& area, QColor colour, int tolerance) {
  int n = 0;
  for (int y = area.top(); y <= area.bottom(); ++y)
    for (int x = area.left(); x <= area.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) <= tolerance &&
          std::abs(c.green() - colour.green()) <= tolerance &&
          std::abs(c.blue() - colour.blue()) <= tolerance)
        ++n;
    }
  return n;
}

TEST(GuiApp, ScreenshotShowsTheSampleTrajectory) {
  TempDir dir;
  const std::string shot = dir / "shot.png";
  const auto r = RunProcess(Rivage() + " " + testing::SymphonySample() + " --screenshot " + shot);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  QImage image(QString::fromStdString(shot));
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.width(), 1400);
  // The map fills the left of the window: the sample's 41 s track is drawn in survey colour 0
  // (orange, 255,160,0), and only there.
  const QRect map(0, 30, image.width() * 0.7, image.height() * 0.72);
  const int on_map = CountNear(image, map, QColor(255, 160, 0), 40);
  EXPECT_GT(on_map, 200) << "trajectory pixels on the map";
  // The track runs mostly north-south and is fitted to the view: it spans most map rows.
  int rows = 0;
  for (int y = map.top(); y <= map.bottom(); ++y)
    rows += CountNear(image, QRect(map.left(), y, map.width(), 1), QColor(255, 160, 0), 40) > 0;
  EXPECT_GT(rows, map.height() * 0.6) << "rows crossed by the trajectory";
  const QRect right(image.width() * 0.8, 30, image.width() * 0.2 - 1, image.height() * 0.3);
  EXPECT_LT(CountNear(image, right, QColor(255, 160, 0), 40), 50);
  // The first frame (image 5783 exists) is shown, not the "missing" placeholder: many colours.
  QSet<QRgb> colours;
  for (int y = right.top(); y <= right.bottom(); y += 2)
    for (int x = right.left(); x <= right.right(); x += 2) colours.insert(image.pixel(x, y));
  EXPECT_GT(colours.size(), 500);
}

TEST(GuiApp, UnreadableFolderStillOpensAndSaysWhy) {
  TempDir dir;
  const std::string shot = dir / "none.png";
  const auto r = RunProcess(Rivage() + " " + (dir / "missing") + " --screenshot " + shot);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_FALSE(QImage(QString::fromStdString(shot)).isNull());
  // The why: the folder, and what is wrong with it.
  EXPECT_NE(r.output.find("rivage: " + (dir / "missing") + ": no such folder"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace rivage
