#include "core/align/alignment.h"

#include <cmath>

#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace rivage::align {

void WriteAlignmentCsv(const std::string& path, const Alignment& alignment) {
  std::string out = "a_seq,b_seq,score\n";
  for (const FrameMatch& m : alignment.matches) {
    out += StringPrintf("%lld,%lld,%.9g\n", static_cast<long long>(m.a_seq),
                        static_cast<long long>(m.b_seq), m.score);
  }
  WriteTextFile(path, out);
}

Alignment ReadAlignmentCsv(const std::string& path) {
  const std::string text = ReadTextFile(path);
  Alignment alignment;
  std::vector<std::string_view> fields;
  bool header_seen = false;
  ForEachLine(text, [&](std::string_view line, int number) {
    if (Trim(line).empty() || StartsWith(Trim(line), "#")) return;
    SplitFields(line, ',', &fields);
    const auto where = [&] { return StringPrintf("%s:%d: ", path.c_str(), number); };
    if (!header_seen) {
      header_seen = true;
      if (fields.size() >= 2 && ToLower(fields[0]) == "a_seq" && ToLower(fields[1]) == "b_seq") {
        return;
      }
    }
    if (fields.size() < 2) throw Error(where() + "expected a_seq,b_seq[,score]");
    const auto a = ParseInteger(fields[0]);
    const auto b = ParseInteger(fields[1]);
    if (!a || !b) {
      throw Error(where() + "a_seq and b_seq must be integers, got '" + std::string(fields[0]) +
                  "', '" + std::string(fields[1]) + "'");
    }
    FrameMatch m;
    m.a_seq = *a;
    m.b_seq = *b;
    if (fields.size() >= 3 && !fields[2].empty()) {
      const auto s = ParseDouble(fields[2]);
      if (!s || !std::isfinite(*s)) {
        throw Error(where() + "score is not a finite number: '" + std::string(fields[2]) + "'");
      }
      m.score = *s;
    }
    alignment.matches.push_back(m);
  });
  if (alignment.matches.empty()) throw Error(path + ": no frame pair in the alignment");
  return alignment;
}

}  // namespace rivage::align
