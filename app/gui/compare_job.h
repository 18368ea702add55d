#pragma once

#include <string>

namespace rivage {
class Feedback;
namespace engine {
class Engine;
}
namespace project {
class Project;
}

// Compares survey b onto survey a of the project at `project_path` with the default options
// (compare::CompareSurveys, as `rivage-cli compare`), its steps on `engine`. Writes through
// `writer` when the window holds the project for writing (its labels' writer: one process,
// one lock); otherwise opens the project read-write for the run (refused, with the reason,
// when another process writes it). The window keeps reading through its own read-only
// connection.
// Throws rivage::Error (rivage::Cancelled when `feedback` is cancelled). Blocks: call it from a
// thread of its own, never from an engine task (it waits for the tasks it adds).
void RunComparison(project::Project* writer, const std::string& project_path,
                   engine::Engine& engine, const std::string& a, const std::string& b,
                   Feedback* feedback);

}  // namespace rivage
