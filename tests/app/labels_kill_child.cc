// The child of labels_kill_test: the real workstation window on project argv[1], comparison
// argv[2], typing the quality keys g, c, b one by one into the flicker viewer. After each
// key it reads the newest label back from the file through a second, read-only connection
// and only then reports it on stdout ("acked ID VALUE", flushed), until it is killed (or
// after 3000 labels).
#include <QApplication>
#include <QKeyEvent>
#include <QStandardPaths>
#include <cstdio>
#include <string>

#include "app/gui/comparison_controller.h"
#include "app/gui/main_window.h"
#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "tests/support/qt_app.h"
#include "widgets/tasks/task_manager.h"
#include "widgets/viewers/flicker_panel.h"
#include "widgets/viewers/flicker_view.h"

int main(int argc, char** argv) {
  using namespace rivage;
  if (argc != 3) {
    std::fprintf(stderr, "usage: labels_kill_child P.rivage COMPARISON\n");
    return 2;
  }
  QStandardPaths::setTestModeEnabled(true);
  QApplication* app = testing::App();
  (void)app;
  const std::string path = argv[1];
  const int64_t comparison = std::stoll(argv[2]);
  MainWindow window;
  window.resize(1200, 800);
  window.show();
  window.openPath(QString::fromStdString(path));
  if (!window.tasks()->waitForIdle(20000) ||
      !window.comparisons()->showPair(comparison, 0).isEmpty() ||
      !testing::WaitFor([&] { return window.comparisons()->pairShown(); })) {
    std::fprintf(stderr, "the window did not show pair 0\n");
    return 3;
  }
  project::Project reader = project::Project::Open(path, project::OpenMode::kReadOnly);
  labels::LabelStore store(&reader);
  const char* const kKeys[] = {"g", "c", "b"};
  const char* const kValues[] = {"precise", "coarse", "misaligned"};
  for (int i = 0; i < 3000; ++i) {
    const QString text = QString::fromLatin1(kKeys[i % 3]);
    QKeyEvent press(QEvent::KeyPress, Qt::Key_unknown, Qt::NoModifier, text);
    QKeyEvent release(QEvent::KeyRelease, Qt::Key_unknown, Qt::NoModifier, text);
    QApplication::sendEvent(window.flicker()->view(), &press);
    QApplication::sendEvent(window.flicker()->view(), &release);
    QApplication::processEvents();
    const std::vector<labels::Label> stored = store.Labels(comparison);
    if (stored.empty() || stored.back().value != kValues[i % 3]) {
      std::fprintf(stderr, "label %d was not read back\n", i);
      return 3;
    }
    std::printf("acked %lld %s\n", static_cast<long long>(stored.back().id),
                stored.back().value.c_str());
    std::fflush(stdout);
  }
  return 0;
}
