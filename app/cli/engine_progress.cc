#include "app/cli/engine_progress.h"

#include "core/engine/engine.h"
#include "core/util/text.h"

namespace rivage::cli {

EngineProgressBar::EngineProgressBar(engine::Engine* engine, std::string label)
    : engine_(engine), bar_(std::move(label)) {
  // Called on worker threads; ProgressBar locks and limits its own redraws.
  observer_ = engine_->AddObserver([this](const engine::TaskStatus&) {
    const engine::EngineSummary s = engine_->Summary();
    std::string message;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!s.message.empty()) message_ = s.message;
      message = message_;
    }
    bar_.Update(s.progress,
                StringPrintf("%d/%d ", s.done + s.failed + s.cancelled, s.total()) + message);
  });
}

EngineProgressBar::~EngineProgressBar() {
  engine_->RemoveObserver(observer_);
  bar_.Finish();
}

}  // namespace rivage::cli
