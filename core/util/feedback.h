#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <string>

namespace rivage {

// Progress and cancellation for long operations, in the spirit of QgsFeedback: the worker
// calls SetProgress() and polls IsCancelled(); any thread may call Cancel(). A listener, if
// set, is called on the worker's thread and must be cheap and thread-safe.
class Feedback {
 public:
  using Listener = std::function<void(double fraction, const std::string& message)>;

  Feedback() = default;
  explicit Feedback(Listener listener) : listener_(std::move(listener)) {}
  Feedback(const Feedback&) = delete;
  Feedback& operator=(const Feedback&) = delete;

  void Cancel() { cancelled_.store(true); }
  bool IsCancelled() const { return cancelled_.load(); }
  // Throws rivage::Cancelled when cancelled; call at safe points of a loop.
  void ThrowIfCancelled() const;

  // fraction in [0, 1]; values outside are clamped. The message is optional.
  void SetProgress(double fraction, const std::string& message = {});
  double Progress() const { return progress_.load(); }
  std::string Message() const;

 private:
  Listener listener_;
  std::atomic<bool> cancelled_{false};
  std::atomic<double> progress_{0.0};
  mutable std::mutex message_mutex_;
  std::string message_;
};

// Maps a sub-step's [0, 1] onto [begin, end] of a parent Feedback, so a function that takes
// a Feedback can be called as one stage of a longer job. Cancellation goes through to the
// parent. A null parent is allowed (everything becomes a no-op).
class FeedbackStage {
 public:
  FeedbackStage(Feedback* parent, double begin, double end)
      : parent_(parent), begin_(begin), end_(end) {}
  void SetProgress(double fraction, const std::string& message = {}) const;
  bool IsCancelled() const { return parent_ != nullptr && parent_->IsCancelled(); }
  void ThrowIfCancelled() const;

 private:
  Feedback* parent_;
  double begin_;
  double end_;
};

}  // namespace rivage
