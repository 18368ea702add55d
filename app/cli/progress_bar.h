#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace rivage::cli {

// A one-line progress bar on stderr for long CLI work. Redraws at most 10 times a second;
// when stderr is not a terminal it prints a plain line every 10 % instead.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void Update(double fraction, const std::string& message);
  void Finish();

 private:
  std::mutex mutex_;
  std::string label_;
  bool tty_;
  bool finished_ = false;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point last_draw_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rivage::cli
