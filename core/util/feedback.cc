#include "core/util/feedback.h"

#include <algorithm>

#include "core/util/error.h"

namespace rivage {

void Feedback::ThrowIfCancelled() const {
  if (IsCancelled()) throw Cancelled();
}

void Feedback::SetProgress(double fraction, const std::string& message) {
  fraction = std::clamp(fraction, 0.0, 1.0);
  progress_.store(fraction);
  if (!message.empty()) {
    std::lock_guard<std::mutex> lock(message_mutex_);
    message_ = message;
  }
  if (listener_) listener_(fraction, message);
  if (parent_ != nullptr && reports_)
    parent_->SetProgress(begin_ + (end_ - begin_) * fraction, message);
}

std::string Feedback::Message() const {
  std::lock_guard<std::mutex> lock(message_mutex_);
  return message_;
}

}  // namespace rivage
