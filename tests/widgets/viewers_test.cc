// The comparison viewers driven as a user would: blink, flip, zoom with the lock, hover.
#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

#include "core/flow/flo_io.h"
#include "tests/support/qt_app.h"
#include "tests/support/temp_dir.h"
#include "widgets/viewers/flicker_view.h"
#include "widgets/viewers/image_cache.h"
#include "widgets/viewers/image_canvas.h"
#include "widgets/viewers/side_by_side_view.h"
#include "widgets/viewers/view_link.h"

namespace rivage {
namespace {

QImage Filled(QColor color, int w = 64, int h = 48) {
  QImage image(w, h, QImage::Format_ARGB32_Premultiplied);
  image.fill(color);
  return image;
}

QRgb CentrePixel(QWidget& w) {
  const QImage shot = w.grab().toImage();
  return shot.pixel(shot.width() / 2, shot.height() / 2);
}

void Press(QWidget& w, int key) {
  QKeyEvent press(QEvent::KeyPress, key, Qt::NoModifier);
  QApplication::sendEvent(&w, &press);
}

void Wheel(QWidget& w, QPointF at, int delta) {
  QWheelEvent wheel(at, w.mapToGlobal(at), QPoint(), QPoint(0, delta), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QApplication::sendEvent(&w, &wheel);
}

void Drag(QWidget& w, QPointF from, QPointF to) {
  QMouseEvent press(QEvent::MouseButtonPress, from, w.mapToGlobal(from), Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&w, &press);
  QMouseEvent move(QEvent::MouseMove, to, w.mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                   Qt::NoModifier);
  QApplication::sendEvent(&w, &move);
  QMouseEvent release(QEvent::MouseButtonRelease, to, w.mapToGlobal(to), Qt::LeftButton,
                      Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(&w, &release);
}

void Hover(QWidget& w, QPointF at) {
  QMouseEvent move(QEvent::MouseMove, at, w.mapToGlobal(at), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(&w, &move);
}

TEST(FlickerView, AlternatesWithTheTimerAndFlipsByKey) {
  testing::App();
  FlickerView view;
  view.resize(320, 240);
  view.setImages({Filled(Qt::red), Filled(Qt::blue)}, {"A", "B"});
  view.show();
  EXPECT_EQ(view.periodMs(), 500);
  EXPECT_EQ(QColor(CentrePixel(view)), QColor(Qt::red));

  view.setPeriodMs(10);
  EXPECT_EQ(view.periodMs(), FlickerView::kMinPeriodMs);  // clamped to 50 ms
  view.setPeriodMs(5000);
  EXPECT_EQ(view.periodMs(), FlickerView::kMaxPeriodMs);
  view.setPeriodMs(60);
  view.setPlaying(true);
  std::vector<int> seen;
  QObject::connect(&view, &FlickerView::phaseChanged, [&](int phase) { seen.push_back(phase); });
  QElapsedTimer timer;
  timer.start();
  while (seen.size() < 3 && timer.elapsed() < 3000)
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen[0], 1);
  EXPECT_EQ(seen[1], 0);
  EXPECT_EQ(seen[2], 1);

  // Space pauses and flips; the picture follows.
  Press(view, Qt::Key_Space);
  EXPECT_FALSE(view.playing());
  const int phase = view.phase();
  EXPECT_EQ(QColor(CentrePixel(view)), phase == 0 ? QColor(Qt::red) : QColor(Qt::blue));
  Press(view, Qt::Key_Space);
  EXPECT_EQ(view.phase(), 1 - phase);
  EXPECT_EQ(QColor(CentrePixel(view)), phase == 0 ? QColor(Qt::blue) : QColor(Qt::red));
  Press(view, Qt::Key_P);
  EXPECT_TRUE(view.playing());
}

TEST(FlickerView, DifferenceBlendSwipeAndTimeLapse) {
  testing::App();
  FlickerView view;
  view.resize(320, 240);
  view.setImages({Filled(QColor(200, 100, 50)), Filled(QColor(50, 100, 250))}, {"A", "B"});
  view.show();
  view.setMode(FlickerView::Mode::kDifference);
  EXPECT_EQ(QColor(CentrePixel(view)), QColor(150, 0, 200));
  view.setMode(FlickerView::Mode::kBlend);
  view.setBlend(0.0);
  EXPECT_EQ(QColor(CentrePixel(view)), QColor(200, 100, 50));
  view.setMode(FlickerView::Mode::kSwipe);
  view.setSwipe(0.25);  // centre right of the split: B
  EXPECT_EQ(QColor(CentrePixel(view)), QColor(50, 100, 250));
  view.setSwipe(0.75);
  EXPECT_EQ(QColor(CentrePixel(view)), QColor(200, 100, 50));

  // Several surveys of one place blink in turn.
  view.setMode(FlickerView::Mode::kFlicker);
  view.setImages({Filled(Qt::red), Filled(Qt::green), Filled(Qt::blue)}, {"1", "2", "3"});
  EXPECT_EQ(view.phase(), 0);
  view.flip();
  view.flip();
  EXPECT_EQ(QColor(CentrePixel(view)), QColor(Qt::blue));
  view.flip();
  EXPECT_EQ(view.phase(), 0);

  // Arrows and PageUp/PageDown ask for the neighbouring pair.
  int next = 0, previous = 0;
  QObject::connect(&view, &FlickerView::nextRequested, [&] { ++next; });
  QObject::connect(&view, &FlickerView::previousRequested, [&] { ++previous; });
  for (int key : {Qt::Key_Right, Qt::Key_PageDown, Qt::Key_Left}) Press(view, key);
  EXPECT_EQ(next, 2);
  EXPECT_EQ(previous, 1);
}

TEST(ViewLink, ZoomAndPanFollowTheLockMode) {
  testing::App();
  ImageCanvas one, two;
  for (ImageCanvas* c : {&one, &two}) {
    c->resize(320, 240);
    c->show();
  }
  one.setImage(Filled(Qt::red, 640, 480));
  two.setImage(Filled(Qt::blue, 320, 240));  // another size: the link is relative
  ViewLink link;
  link.add(&one);
  link.add(&two);
  EXPECT_EQ(link.mode(), LockMode::kZoomPan);

  Wheel(one, QPointF(80, 60), 360);  // zoom in about the upper-left quarter
  EXPECT_GT(one.view().zoom, 1.5);
  EXPECT_EQ(two.view(), one.view());
  // The point under the cursor stayed there.
  EXPECT_NEAR(one.toWidget(QPointF(160, 120)).x(), 80, 1e-6);

  link.setMode(LockMode::kZoom);
  const QPointF centre = two.view().center;
  Drag(one, QPointF(160, 120), QPointF(100, 100));
  EXPECT_NE(one.view().center, centre);
  EXPECT_EQ(two.view().center, centre);  // pan not followed
  Wheel(one, QPointF(160, 120), -120);
  EXPECT_DOUBLE_EQ(two.view().zoom, one.view().zoom);

  link.setMode(LockMode::kNone);
  one.fitToWindow();
  EXPECT_DOUBLE_EQ(one.view().zoom, 1.0);
  EXPECT_GT(two.view().zoom, 1.0);

  two.actualSize();  // 320x240 in 320x240: 1:1 is the fit
  EXPECT_NEAR(two.scale(), 1.0, 1e-9);
}

TEST(SideBySideView, TheCrosshairFollowsTheFlow) {
  testing::App();
  // A 40x30 flow moving every pixel by (+5, -2); images shown at twice its size.
  cv::Mat flow(30, 40, CV_32FC2, cv::Scalar(5.f, -2.f));
  SideBySideView view;
  view.resize(700, 300);
  view.setPair(Filled(Qt::red, 80, 60), Filled(Qt::blue, 80, 60), flow, "A", "B");
  view.show();
  QApplication::processEvents();

  // Hover A's image point (21, 31) (flow pixel (10, 15)): B is marked at (31, 27).
  ImageCanvas* a = view.a();
  Hover(*a, a->toWidget(QPointF(21, 31)));
  ASSERT_TRUE(view.b()->marker().has_value());
  EXPECT_NEAR(view.b()->marker()->x(), 31, 1e-4);
  EXPECT_NEAR(view.b()->marker()->y(), 27, 1e-4);
  EXPECT_NEAR(view.a()->marker()->x(), 21, 1e-4);

  // And back: hover B at (31, 27), A is marked at (21, 31).
  ImageCanvas* b = view.b();
  Hover(*b, b->toWidget(QPointF(31, 27)));
  ASSERT_TRUE(view.a()->marker().has_value());
  EXPECT_NEAR(view.a()->marker()->x(), 21, 1e-4);
  EXPECT_NEAR(view.a()->marker()->y(), 31, 1e-4);

  // Where nothing of A lands (B's left edge), no match is claimed.
  EXPECT_FALSE(view.matchInA(QPointF(1, 30)).has_value());
}

TEST(ImageCache, DecodesOffTheGuiThreadWithinItsBudget) {
  testing::App();
  testing::TempDir dir;
  QStringList paths;
  for (int i = 0; i < 4; ++i) {
    const QString path = QString::fromStdString(dir / ("i" + std::to_string(i) + ".png"));
    ASSERT_TRUE(Filled(QColor(i * 60, 0, 0), 100, 100).save(path));
    paths << path;
  }
  const QString flo = QString::fromStdString(dir / "f.flo");
  flow::WriteFlo(flo.toStdString(), cv::Mat(3, 4, CV_32FC2, cv::Scalar(1.f, 2.f)));
  // Room for two 100x100 ARGB images.
  ImageCache cache(2 * 100 * 100 * 4);
  EXPECT_TRUE(cache.image(paths[0]).isNull());  // queued, not decoded here
  cache.prefetch(paths);
  QElapsedTimer timer;
  timer.start();
  while (cache.pending() > 0 && timer.elapsed() < 5000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  EXPECT_EQ(cache.pending(), 0);
  EXPECT_LE(cache.bytes(), cache.budget());
  EXPECT_TRUE(cache.contains(paths[3]));
  const QImage last = cache.image(paths[3]);
  ASSERT_FALSE(last.isNull());
  EXPECT_EQ(QColor(last.pixel(5, 5)), QColor(180, 0, 0));

  cache.flow(flo);
  cache.image(QString::fromStdString(dir / "missing.png"));
  timer.restart();
  while (cache.pending() > 0 && timer.elapsed() < 5000)
    QApplication::processEvents(QEventLoop::AllEvents, 10);
  const cv::Mat f = cache.flow(flo);
  ASSERT_EQ(f.cols, 4);
  EXPECT_EQ(f.at<cv::Vec2f>(1, 1)[1], 2.f);
  EXPECT_TRUE(cache.error(QString::fromStdString(dir / "missing.png")).contains("missing.png"));
}

}  // namespace
}  // namespace rivage
