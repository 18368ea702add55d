#include "app/gui/compare_job.h"

#include "core/util/error.h"

namespace rivage {

// core/compare's CompareSurveys (the whole comparison on the engine) has not landed yet: until
// it does, the window says so instead of pretending. `rivage-cli compare` makes comparisons,
// and the window shows them.
void RunComparison(const std::string&, engine::Engine&, const std::string& a, const std::string& b,
                   Feedback*) {
  throw Error("comparing " + b + " onto " + a +
              " from the window needs core/compare's CompareSurveys, which is not built yet");
}

}  // namespace rivage
