#pragma once

#include <string>
#include <vector>

#include "core/util/diagnostics.h"

namespace rivage::testing {

// True when `list` holds a diagnostic of `line` whose message contains `fragment`.
inline bool HasDiagnostic(const std::vector<Diagnostic>& list, int line,
                          const std::string& fragment) {
  for (const Diagnostic& d : list)
    if (d.line == line && d.message.find(fragment) != std::string::npos) return true;
  return false;
}

}  // namespace rivage::testing
