#pragma once

#include <string>
#include <vector>

#include "core/util/feedback.h"

namespace rivage::cli {

// The path of a program installed next to this one (e.g. rivage-cli-slam beside rivage-cli);
// the bare name when /proc/self/exe cannot be read.
std::string SiblingProgram(const std::string& name);

// Runs `program args...` as a child process sharing this one's stdout and stderr, and waits.
// A cancel of `feedback` (polled 10 times a second) stops the child (SIGTERM) and throws
// Cancelled. Returns the child's exit code; throws rivage::Error when it cannot be started or
// dies of a signal.
int RunChildProgram(const std::string& program, const std::vector<std::string>& args,
                    Feedback* feedback);

}  // namespace rivage::cli
