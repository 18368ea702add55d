#include "app/gui/compare_job.h"

#include "core/compare/compare_surveys.h"
#include "core/project/project.h"

namespace rivage {

void RunComparison(const std::string& project_path, engine::Engine& engine, const std::string& a,
                   const std::string& b, Feedback* feedback) {
  project::Project writer = project::Project::Open(project_path, project::OpenMode::kReadWrite);
  compare::CompareOptions options;
  options.Check();
  compare::CompareSurveys(writer, engine, a, b, options, feedback);
}

}  // namespace rivage
