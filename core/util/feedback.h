#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <string>

namespace rivage {

// Progress and cancellation for long operations, in the spirit of QgsFeedback: the worker
// calls SetProgress() and polls IsCancelled(); any thread may call Cancel(). A listener, if
// set, is called on the worker's thread and must be cheap and thread-safe.
//
// A sub-range of a feedback is a feedback: `Feedback stage = parent.Sub(0.2, 0.6)` (or
// `Feedback stage(parent_or_null, 0.2, 0.6)`) maps the stage's [0, 1] onto [0.2, 0.6] of the
// parent and is cancelled whenever the parent is, so a function that takes a `Feedback*` can
// run as one stage of a longer job. Cancelling a stage stops that stage only. A stage must
// not outlive its parent.
class Feedback {
 public:
  using Listener = std::function<void(double fraction, const std::string& message)>;

  Feedback() = default;
  explicit Feedback(Listener listener) : listener_(std::move(listener)) {}
  // `parent` may be null: the stage is then a standalone Feedback.
  Feedback(Feedback* parent, double begin, double end)
      : parent_(parent), begin_(begin), end_(end) {}
  Feedback(const Feedback&) = delete;
  Feedback& operator=(const Feedback&) = delete;

  // The stage [begin, end] of this feedback (guaranteed copy elision: no move needed).
  Feedback Sub(double begin, double end) { return Feedback(this, begin, end); }
  // A feedback cancelled whenever this one is, that reports no progress to it: for a job that
  // runs beside the one that reports (on another thread, where this one's listener must not
  // be called).
  Feedback Watch() { return Feedback(this, 0.0, 0.0, false); }

  void Cancel() { cancelled_.store(true); }
  // True when this feedback or any feedback it is a stage of was cancelled.
  bool IsCancelled() const {
    return cancelled_.load() || (parent_ != nullptr && parent_->IsCancelled());
  }
  // Throws rivage::Cancelled when cancelled; call at safe points of a loop.
  void ThrowIfCancelled() const;

  // fraction in [0, 1]; values outside are clamped. The message is optional. A stage also
  // reports to its parent, mapped onto its range.
  void SetProgress(double fraction, const std::string& message = {});
  // This feedback's own fraction (for a stage: of the stage, not of the parent).
  double Progress() const { return progress_.load(); }
  std::string Message() const;

 private:
  Feedback(Feedback* parent, double begin, double end, bool reports)
      : parent_(parent), begin_(begin), end_(end), reports_(reports) {}

  Listener listener_;
  Feedback* parent_ = nullptr;
  double begin_ = 0.0;
  double end_ = 1.0;
  bool reports_ = true;  // false: a Watch(), which passes no progress to its parent
  std::atomic<bool> cancelled_{false};
  std::atomic<double> progress_{0.0};
  mutable std::mutex message_mutex_;
  std::string message_;
};

}  // namespace rivage
