#pragma once

#include <string>
#include <vector>

namespace rivage {

// One problem found in an input file, located as precisely as the reader can: the file,
// the 1-based line (0 when not about a line) and a sentence for the user.
struct Diagnostic {
  enum class Severity { kWarning, kError };
  Severity severity = Severity::kWarning;
  std::string file;
  int line = 0;
  std::string message;

  // "file:line: message" (or "file: message"), the form editors and terminals link.
  std::string ToString() const;
};

class Diagnostics {
 public:
  void Warn(std::string file, int line, std::string message);
  void Fail(std::string file, int line, std::string message);

  const std::vector<Diagnostic>& warnings() const { return warnings_; }
  const std::vector<Diagnostic>& errors() const { return errors_; }
  bool HasErrors() const { return !errors_.empty(); }

 private:
  std::vector<Diagnostic> warnings_;
  std::vector<Diagnostic> errors_;
};

}  // namespace rivage
