#include "core/engine/engine.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "core/util/error.h"
#include "core/util/feedback.h"
#include "tests/support/time_budget.h"

namespace rivage::engine {
namespace {

using std::chrono::milliseconds;

// Polls its feedback every 10 ms until cancelled or `limit` has passed.
void Spin(Feedback& feedback, std::atomic<bool>* started,
          milliseconds limit = milliseconds(20000)) {
  started->store(true);
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    feedback.ThrowIfCancelled();
    std::this_thread::sleep_for(milliseconds(10));
  }
}

EngineOptions Options(int threads, double progress_interval_s = 0.1) {
  EngineOptions options;
  options.threads = threads;
  options.progress_interval_s = progress_interval_s;
  return options;
}

void WaitUntil(const std::atomic<bool>& flag) {
  while (!flag.load()) std::this_thread::sleep_for(milliseconds(1));
}

TEST(Engine, RunsDependenciesFirst) {
  Engine engine(Options(2));
  std::mutex mutex;
  std::vector<std::string> order;
  auto record = [&](const std::string& name) {
    return [&, name](Feedback&) {
      std::this_thread::sleep_for(milliseconds(5));
      std::lock_guard<std::mutex> lock(mutex);
      order.push_back(name);
    };
  };
  const task_t a = engine.Add({"a", record("a")});
  const task_t b = engine.Add({"b", record("b"), {a}});
  const task_t c = engine.Add({"c", record("c"), {a}});
  const task_t d = engine.Add({"d", record("d"), {b, c}});
  engine.WaitAll();
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order.front(), "a");
  EXPECT_EQ(order.back(), "d");
  for (task_t id : {a, b, c, d}) EXPECT_EQ(engine.Status(id).state, TaskState::kDone);
  EXPECT_EQ(engine.Status(d).progress, 1.0);
  EXPECT_THROW(engine.Add({"e", record("e"), {42}}), Error);
  EXPECT_THROW(engine.Status(42), Error);
}

TEST(Engine, ErrorsReachWhoeverWaitsAndDependantsSayWhy) {
  Engine engine(Options(2));
  std::atomic<int> ran{0};
  const task_t load = engine.Add({"load", [](Feedback&) { throw Error("data.csv:3: broken"); }});
  const task_t use = engine.Add({"use", [&](Feedback&) { ++ran; }, {load}});
  const task_t later = engine.Add({"later", [&](Feedback&) { ++ran; }, {use}});
  try {
    engine.Wait(load);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "data.csv:3: broken");
  }
  engine.WaitIdle();
  EXPECT_EQ(ran.load(), 0);
  EXPECT_EQ(engine.Status(use).state, TaskState::kFailed);
  EXPECT_EQ(engine.Status(use).error, "not run: 'load' (#1) failed: data.csv:3: broken");
  EXPECT_EQ(engine.Status(later).error, "not run: 'load' (#1) failed: data.csv:3: broken");
  try {
    engine.Wait(later);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "not run: 'load' (#1) failed: data.csv:3: broken");
  }
  // A task added after its dependency failed is not run either.
  const task_t late = engine.Add({"late", [&](Feedback&) { ++ran; }, {load}});
  EXPECT_EQ(engine.Status(late).state, TaskState::kFailed);
  try {
    engine.WaitAll();
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "data.csv:3: broken");  // the cause, not a "not run"
  }
  EXPECT_EQ(ran.load(), 0);
}

TEST(Engine, CancelStopsARunningTaskWithinASecondAndItsDependants) {
  Engine engine(Options(2));
  std::atomic<bool> started{false};
  std::atomic<int> ran{0};
  const task_t spin = engine.Add({"spin", [&](Feedback& f) { Spin(f, &started); }});
  const task_t next = engine.Add({"next", [&](Feedback&) { ++ran; }, {spin}});
  WaitUntil(started);
  EXPECT_EQ(engine.Status(spin).state, TaskState::kRunning);
  const auto t0 = std::chrono::steady_clock::now();
  engine.Cancel(spin);
  EXPECT_THROW(engine.Wait(spin), Cancelled);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, testing::TimeBudget(std::chrono::seconds(1)));
  EXPECT_EQ(engine.Status(spin).state, TaskState::kCancelled);
  EXPECT_EQ(engine.Status(next).state, TaskState::kCancelled);
  EXPECT_EQ(engine.Status(next).error, "not run: 'spin' (#1) was cancelled");
  EXPECT_THROW(engine.Wait(next), Cancelled);
  EXPECT_EQ(ran.load(), 0);
}

TEST(Engine, CancelAllStopsRunningAndQueuedTasks) {
  Engine engine(Options(1));
  std::atomic<bool> started{false};
  std::atomic<int> ran{0};
  engine.Add({"spin", [&](Feedback& f) { Spin(f, &started); }});
  for (int i = 0; i < 5; ++i) engine.Add({"queued", [&](Feedback&) { ++ran; }});
  WaitUntil(started);
  EngineSummary summary = engine.Summary();
  EXPECT_EQ(summary.running, 1);
  EXPECT_EQ(summary.queued, 5);
  EXPECT_DOUBLE_EQ(summary.progress, 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  engine.CancelAll();
  EXPECT_THROW(engine.WaitAll(), Cancelled);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, testing::TimeBudget(std::chrono::seconds(1)));
  EXPECT_EQ(ran.load(), 0);
  for (const TaskStatus& s : engine.Statuses()) EXPECT_EQ(s.state, TaskState::kCancelled) << s.id;
  summary = engine.Summary();
  EXPECT_EQ(summary.cancelled, 6);
  EXPECT_DOUBLE_EQ(summary.progress, 1.0);
}

TEST(Engine, SkipsWorkAlreadyDone) {
  std::mutex mutex;
  std::set<std::string> stored = {"k1", "k3"};  // as if a first run had stored these
  std::atomic<int> ran{0};
  Engine engine(Options(2));
  std::vector<task_t> ids;
  for (int k = 0; k < 5; ++k) {
    TaskSpec spec;
    spec.name = "pair " + std::to_string(k);
    spec.key = "k" + std::to_string(k);
    spec.is_done = [&, key = spec.key] {
      std::lock_guard<std::mutex> lock(mutex);
      return stored.count(key) > 0;
    };
    spec.run = [&, key = spec.key](Feedback&) {
      ++ran;
      std::lock_guard<std::mutex> lock(mutex);
      stored.insert(key);
    };
    ids.push_back(engine.Add(std::move(spec)));
  }
  engine.WaitAll();
  EXPECT_EQ(ran.load(), 3);
  EXPECT_EQ(stored.size(), 5u);
  const EngineSummary summary = engine.Summary();
  EXPECT_EQ(summary.done, 5);
  EXPECT_EQ(summary.skipped, 2);
  EXPECT_EQ(summary.total(), 5);
  EXPECT_DOUBLE_EQ(summary.progress, 1.0);
  for (int k = 0; k < 5; ++k) {
    const TaskStatus s = engine.Status(ids[k]);
    EXPECT_EQ(s.state, TaskState::kDone);
    EXPECT_EQ(s.skipped, k == 1 || k == 3) << k;
    EXPECT_EQ(s.key, "k" + std::to_string(k));
  }
}

TEST(Engine, ObserversSeeStatesAndProgress) {
  std::mutex mutex;
  std::vector<TaskStatus> seen;
  Engine engine(Options(1, 0.0));
  engine.AddObserver([&](const TaskStatus& s) {
    std::lock_guard<std::mutex> lock(mutex);
    seen.push_back(s);
  });
  const task_t id = engine.Add({"count", [](Feedback& f) {
                                  for (int i = 1; i <= 4; ++i) {
                                    f.SetProgress(i / 4.0, "step " + std::to_string(i));
                                    std::this_thread::sleep_for(milliseconds(20));
                                  }
                                }});
  engine.Wait(id);
  engine.WaitIdle();
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen.front().state, TaskState::kQueued);
  EXPECT_EQ(seen.back().state, TaskState::kDone);
  bool saw_half = false, saw_eta = false;
  for (const TaskStatus& s : seen) {
    if (s.state == TaskState::kRunning && s.progress == 0.5) {
      saw_half = true;
      EXPECT_EQ(s.message, "step 2");
    }
    if (s.state == TaskState::kRunning && s.eta_s > 0) saw_eta = true;
  }
  EXPECT_TRUE(saw_half);
  EXPECT_TRUE(saw_eta);
  EXPECT_GT(seen.back().elapsed_s, 0.05);
}

TEST(Engine, TasksMayAddTasksAndWaitAllWaitsForThem) {
  Engine engine(Options(2));
  std::atomic<int> ran{0};
  engine.Add({"plan", [&](Feedback&) {
                std::vector<task_t> parts;
                for (int i = 0; i < 10; ++i)
                  parts.push_back(engine.Add({"part", [&](Feedback&) { ++ran; }}));
                engine.Add({"merge", [&](Feedback&) { ran += 100; }, parts});
              }});
  engine.WaitAll();
  EXPECT_EQ(ran.load(), 110);
  EXPECT_EQ(engine.Statuses().size(), 12u);
}

TEST(Engine, OptionsAreChecked) {
  EXPECT_THROW(Engine(Options(-1)), Error);
  EXPECT_GE(Engine().threads(), 1);
  Engine engine(Options(1));
  EXPECT_THROW(engine.Add({"nothing", nullptr}), Error);
}

}  // namespace
}  // namespace rivage::engine
