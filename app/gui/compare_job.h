#pragma once

#include <string>

namespace rivage {
class Feedback;
namespace engine {
class Engine;
}

// Compares survey b onto survey a of the project at `project_path` with the default options
// (compare::CompareSurveys, as `rivage-cli compare`), its steps on `engine`. Opens the project
// read-write for the run: the window keeps reading through its own read-only connection.
// Throws rivage::Error (rivage::Cancelled when `feedback` is cancelled). Blocks: call it from a
// thread of its own, never from an engine task (it waits for the tasks it adds).
void RunComparison(const std::string& project_path, engine::Engine& engine, const std::string& a,
                   const std::string& b, Feedback* feedback);

}  // namespace rivage
