#include "core/util/diagnostics.h"

namespace rivage {

std::string Diagnostic::ToString() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  out += severity == Severity::kError ? "error: " : "warning: ";
  out += message;
  return out;
}

void Diagnostics::Warn(std::string file, int line, std::string message) {
  warnings_.push_back({Diagnostic::Severity::kWarning, std::move(file), line, std::move(message)});
}

void Diagnostics::Fail(std::string file, int line, std::string message) {
  errors_.push_back({Diagnostic::Severity::kError, std::move(file), line, std::move(message)});
}

}  // namespace rivage
