#pragma once

#include <mutex>
#include <string>

#include "app/cli/progress_bar.h"

namespace rivage::engine {
class Engine;
}

namespace rivage::cli {

// The terminal progress bar of a command that runs an engine: overall progress over every
// task (EngineSummary), with the latest message and the count of tasks done. Follows the
// engine from construction to destruction (destroy it before the engine).
class EngineProgressBar {
 public:
  EngineProgressBar(engine::Engine* engine, std::string label);
  ~EngineProgressBar();
  EngineProgressBar(const EngineProgressBar&) = delete;
  EngineProgressBar& operator=(const EngineProgressBar&) = delete;

 private:
  engine::Engine* engine_;
  ProgressBar bar_;
  std::mutex mutex_;
  std::string message_;  // the latest message of a running task, kept once it ends
  int observer_ = 0;
};

}  // namespace rivage::cli
