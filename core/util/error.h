#pragma once

#include <stdexcept>
#include <string>

namespace rivage {

// The one exception type of core/. Its message is meant for the user: it names the file,
// line or field at fault, so callers print it as is.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Raised when a long operation stops because its Feedback was cancelled.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace rivage

// Throws rivage::Error with `message` when `condition` is false. For option checks and
// input validation, not for internal invariants.
#define RIVAGE_CHECK(condition, message)                           \
  do {                                                             \
    if (!(condition)) throw ::rivage::Error(std::string(message)); \
  } while (false)
