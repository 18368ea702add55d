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
  // stderr is not a terminal here: one line per tenth.
  EXPECT_NE(out.find("compare: 100% 4/4 pair 3"), std::string::npos) << out;
  EXPECT_NE(out.find("compare:  50% 2/4"), std::string::npos) << out;
}

}  // namespace
}  // namespace rivage::cli
