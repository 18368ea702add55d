#include "widgets/tasks/task_manager.h"

#include <gtest/gtest.h>

#include <QThread>
#include <thread>

#include "core/util/error.h"
#include "core/util/feedback.h"
#include "tests/support/qt_app.h"

namespace rivage {
namespace {

// Counts to `steps`, reporting progress; records where finished() ran.
class CountingTask : public Task {
 public:
  CountingTask(int steps, bool fail, Qt::HANDLE* finished_thread, QString* outcome)
      : steps_(steps), fail_(fail), finished_thread_(finished_thread), outcome_(outcome) {}
  QString description() const override { return QStringLiteral("counting"); }
  void run(Feedback& feedback) override {
    for (int i = 0; i < steps_; ++i) {
      feedback.ThrowIfCancelled();
      feedback.SetProgress((i + 1.0) / steps_);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (fail_) throw Error("data.csv:3: broken");
  }
  void finished(bool ok, bool cancelled, const QString& error) override {
    *finished_thread_ = QThread::currentThreadId();
    *outcome_ = ok ? QStringLiteral("ok") : cancelled ? QStringLiteral("cancelled") : error;
  }

 private:
  int steps_;
  bool fail_;
  Qt::HANDLE* finished_thread_;
  QString* outcome_;
};

TEST(TaskManager, RunsInBackgroundAndFinishesOnTheGuiThread) {
  testing::App();
  TaskManager manager;
  double last = -1;
  QObject::connect(&manager, &TaskManager::progressChanged,
                   [&](const QString&, double f) { last = f; });
  Qt::HANDLE thread = nullptr;
  QString outcome;
  manager.addTask(std::make_unique<CountingTask>(50, false, &thread, &outcome));
  EXPECT_EQ(manager.activeCount(), 1);
  ASSERT_TRUE(manager.waitForIdle(10000));
  EXPECT_EQ(outcome, "ok");
  EXPECT_EQ(thread, QThread::currentThreadId());
  EXPECT_GT(last, 0.5);
}

TEST(TaskManager, ErrorsArriveWithTheirMessage) {
  testing::App();
  TaskManager manager;
  Qt::HANDLE thread = nullptr;
  QString outcome, signalled;
  QObject::connect(&manager, &TaskManager::taskFinished,
                   [&](const QString&, bool, const QString& e) { signalled = e; });
  manager.addTask(std::make_unique<CountingTask>(3, true, &thread, &outcome));
  ASSERT_TRUE(manager.waitForIdle(10000));
  EXPECT_EQ(outcome, "data.csv:3: broken");
  EXPECT_EQ(signalled, "data.csv:3: broken");
}

TEST(TaskManager, ATaskFailingAtOnceStillFinishesOnTheGuiThread) {
  testing::App();
  TaskManager manager;
  for (int i = 0; i < 20; ++i) {  // the engine may be done before addTask returns
    Qt::HANDLE thread = nullptr;
    QString outcome;
    manager.addTask(std::make_unique<CountingTask>(0, true, &thread, &outcome));
    EXPECT_EQ(manager.activeCount(), 1);
    ASSERT_TRUE(manager.waitForIdle(10000));
    EXPECT_EQ(outcome, "data.csv:3: broken");
    EXPECT_EQ(thread, QThread::currentThreadId());
  }
}

TEST(TaskManager, CancelStopsTheWork) {
  testing::App();
  TaskManager manager;
  Qt::HANDLE thread = nullptr;
  QString outcome;
  manager.addTask(std::make_unique<CountingTask>(100000, false, &thread, &outcome));
  manager.cancelAll();
  ASSERT_TRUE(manager.waitForIdle(10000));
  EXPECT_EQ(outcome, "cancelled");
}

TEST(TaskManager, GivesIdsPerTaskCancelAndStatus) {
  testing::App();
  TaskManager manager(nullptr, 2);
  Qt::HANDLE thread1 = nullptr, thread2 = nullptr;
  QString outcome1, outcome2;
  const engine::task_t slow =
      manager.addTask(std::make_unique<CountingTask>(100000, false, &thread1, &outcome1));
  const engine::task_t quick =
      manager.addTask(std::make_unique<CountingTask>(20, false, &thread2, &outcome2));
  EXPECT_NE(slow, quick);
  EXPECT_EQ(manager.activeCount(), 2);
  manager.cancel(slow);
  ASSERT_TRUE(manager.waitForIdle(10000));
  EXPECT_EQ(outcome1, "cancelled");
  EXPECT_EQ(outcome2, "ok");
  ASSERT_NE(manager.status(slow), nullptr);
  EXPECT_EQ(manager.status(slow)->state, engine::TaskState::kCancelled);
  EXPECT_EQ(manager.status(quick)->state, engine::TaskState::kDone);
  EXPECT_EQ(manager.status(quick)->name, "counting");
  EXPECT_EQ(manager.statuses().size(), 2u);
  EXPECT_EQ(manager.status(12345), nullptr);
}

TEST(TaskManager, DependantsOfAFailedTaskSayWhyOnTheGuiThread) {
  testing::App();
  TaskManager manager;
  Qt::HANDLE thread1 = nullptr, thread2 = nullptr;
  QString outcome1, outcome2;
  const engine::task_t first =
      manager.addTask(std::make_unique<CountingTask>(3, true, &thread1, &outcome1));
  manager.addTask(std::make_unique<CountingTask>(3, false, &thread2, &outcome2), {first});
  ASSERT_TRUE(manager.waitForIdle(10000));
  EXPECT_EQ(outcome1, "data.csv:3: broken");
  EXPECT_EQ(outcome2, "not run: 'counting' (#1) failed: data.csv:3: broken");
  EXPECT_EQ(thread2, QThread::currentThreadId());
}

}  // namespace
}  // namespace rivage
