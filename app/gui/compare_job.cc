#include "app/gui/compare_job.h"

#include "core/compare/compare_surveys.h"
#include "core/project/project.h"

namespace rivage {

void RunComparison(project::Project* writer, const std::string& project_path,
                   engine::Engine& engine, const std::string& a, const std::string& b,
                   Feedback* feedback) {
  compare::CompareOptions options;
  options.Check();
  if (writer != nullptr && !writer->read_only()) {
    compare::CompareSurveys(*writer, engine, a, b, options, feedback);
    return;
  }
  project::Project own = project::Project::Open(project_path, project::OpenMode::kReadWrite);
  compare::CompareSurveys(own, engine, a, b, options, feedback);
}

}  // namespace rivage
