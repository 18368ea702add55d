#include "core/align/cost_matrix.h"

#include <unordered_map>

#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace rivage::align {
namespace {

std::string Where(const std::string& path, int line) {
  return StringPrintf("%s:%d: ", path.c_str(), line);
}

seq_t ParseSeq(std::string_view field, const std::string& path, int line) {
  const auto v = ParseInteger(field);
  if (!v) throw Error(Where(path, line) + "not an image seq: '" + std::string(field) + "'");
  return *v;
}

}  // namespace

size_t CostMatrix::CountFinite() const {
  size_t n = 0;
  for (float v : values) n += std::isfinite(v);
  return n;
}

void WriteCostMatrixCsv(const std::string& path, const CostMatrix& matrix) {
  std::string out = "a_seq\\b_seq";
  for (seq_t b : matrix.b_seqs) out += StringPrintf(",%lld", static_cast<long long>(b));
  out += '\n';
  for (size_t i = 0; i < matrix.rows(); ++i) {
    out += StringPrintf("%lld", static_cast<long long>(matrix.a_seqs[i]));
    for (size_t j = 0; j < matrix.cols(); ++j) {
      out += ',';
      const float v = matrix.at(i, j);
      if (std::isfinite(v)) out += StringPrintf("%.7g", v);
    }
    out += '\n';
  }
  WriteTextFile(path, out);
}

CostMatrix ReadCostMatrixCsv(const std::string& path) {
  const std::string text = ReadTextFile(path);
  CostMatrix m;
  std::vector<std::string_view> fields;
  std::vector<float> row;
  ForEachLine(text, [&](std::string_view line, int number) {
    if (Trim(line).empty()) return;
    SplitFields(line, ',', &fields);
    if (number == 1) {
      for (size_t k = 1; k < fields.size(); ++k) m.b_seqs.push_back(ParseSeq(fields[k], path, 1));
      return;
    }
    if (fields.size() != m.b_seqs.size() + 1) {
      throw Error(Where(path, number) +
                  StringPrintf("expected %zu values, got %zu", m.b_seqs.size(), fields.size() - 1));
    }
    m.a_seqs.push_back(ParseSeq(fields[0], path, number));
    for (size_t k = 1; k < fields.size(); ++k) {
      if (fields[k].empty()) {
        m.values.push_back(NAN);
        continue;
      }
      const auto v = ParseDouble(fields[k]);
      if (!v) throw Error(Where(path, number) + "not a number: '" + std::string(fields[k]) + "'");
      m.values.push_back(static_cast<float>(*v));
    }
  });
  if (m.b_seqs.empty()) throw Error(path + ": no column in the cost matrix");
  m.a_times.assign(m.rows(), 0.0);
  m.b_times.assign(m.cols(), 0.0);
  return m;
}

void WritePathCsv(const std::string& path, const CostMatrix& matrix,
                  const std::vector<PathCell>& cells) {
  std::string out = "a_seq,b_seq,cost\n";
  for (const PathCell& c : cells) {
    const float v = matrix.at(c.i, c.j);
    out += StringPrintf("%lld,%lld,", static_cast<long long>(matrix.a_seqs[c.i]),
                        static_cast<long long>(matrix.b_seqs[c.j]));
    if (std::isfinite(v)) out += StringPrintf("%.7g", v);
    out += '\n';
  }
  WriteTextFile(path, out);
}

std::vector<PathCell> ReadPathCsv(const std::string& path, const CostMatrix& matrix) {
  std::unordered_map<seq_t, int> rows, cols;
  for (size_t i = 0; i < matrix.rows(); ++i) rows[matrix.a_seqs[i]] = static_cast<int>(i);
  for (size_t j = 0; j < matrix.cols(); ++j) cols[matrix.b_seqs[j]] = static_cast<int>(j);
  const std::string text = ReadTextFile(path);
  std::vector<PathCell> cells;
  std::vector<std::string_view> fields;
  ForEachLine(text, [&](std::string_view line, int number) {
    if (number == 1 || Trim(line).empty()) return;
    SplitFields(line, ',', &fields);
    if (fields.size() < 2) throw Error(Where(path, number) + "expected a_seq,b_seq,cost");
    const auto a = rows.find(ParseSeq(fields[0], path, number));
    const auto b = cols.find(ParseSeq(fields[1], path, number));
    if (a == rows.end() || b == cols.end())
      throw Error(Where(path, number) + "seq not in the cost matrix");
    cells.push_back({a->second, b->second});
  });
  return cells;
}

}  // namespace rivage::align
