#include "app/cli/engine_progress.h"

#include <gtest/gtest.h>

#include "core/engine/engine.h"
#include "core/util/feedback.h"

namespace rivage::cli {
namespace {

TEST(EngineProgressBar, ShowsOverallProgressOfEveryTask) {
  engine::EngineOptions options;
  options.threads = 1;
  options.progress_interval_s = 0.0;
  engine::Engine engine(options);
  ::testing::internal::CaptureStderr();
  {
    EngineProgressBar bar(&engine, "compare");
    for (int i = 0; i < 4; ++i) {
      engine.Add({"pair " + std::to_string(i),
                  [i](Feedback& f) { f.SetProgress(0.5, "pair " + std::to_string(i)); }});
    }
    engine.WaitAll();
  }
  const std::string out = ::testing::internal::GetCapturedStderr();
  // stderr is not a terminal here: a line per tenth reached. How far the bar got before each
  // task was added depends on the worker, but the end does not: every task done, the last
  // message kept.
  EXPECT_NE(out.find("compare: 100% 4/4 pair 3"), std::string::npos) << out;
  EXPECT_EQ(out.find("compare:   0% 0/1"), 0u) << out;
}

}  // namespace
}  // namespace rivage::cli
