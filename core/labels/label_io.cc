#include "core/labels/label_io.h"

#include <charconv>
#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace rivage::labels {
namespace {

constexpr const char* kCsvColumns[] = {
    "id",      "kind",     "comparison",  "pair",   "a_survey",   "a_seq",   "b_survey",
    "b_seq",   "value",    "seconds",     "author", "created_at", "a_width", "a_height",
    "b_width", "b_height", "start_b_seq", "points", "latest"};
constexpr int kNumColumns = sizeof(kCsvColumns) / sizeof(kCsvColumns[0]);

std::set<int64_t> LatestIds(const std::vector<Label>& history) {
  std::set<int64_t> ids;
  for (const Label& l : LatestLabels(history)) ids.insert(l.id);
  return ids;
}

// "ax ay bx by;ax ay bx by"
}  // namespace

std::string PointsToText(const std::vector<PointMatch>& points) {
  std::string out;
  for (const PointMatch& p : points) {
    if (!out.empty()) out += ';';
    out +=
        CsvNumber(p.a_x) + ' ' + CsvNumber(p.a_y) + ' ' + CsvNumber(p.b_x) + ' ' + CsvNumber(p.b_y);
  }
  return out;
}

std::vector<PointMatch> PointsFromText(const std::string& text, const std::string& where) {
  std::vector<PointMatch> points;
  std::vector<std::string_view> groups, numbers;
  if (Trim(text).empty()) return points;
  SplitFields(text, ';', &groups);
  for (std::string_view g : groups) {
    std::string group(g);
    SplitFields(group, ' ', &numbers);
    double v[4];
    bool ok = numbers.size() == 4;
    for (int i = 0; ok && i < 4; ++i) {
      const auto d = ParseDouble(numbers[i]);
      ok = d && std::isfinite(*d);
      if (ok) v[i] = *d;
    }
    if (!ok) throw Error(where + ": points: '" + group + "' is not 'ax ay bx by'");
    points.push_back({v[0], v[1], v[2], v[3]});
  }
  return points;
}

namespace {

int64_t IntField(const std::string& text, const std::string& where, const char* column) {
  const auto v = ParseInteger(text);
  if (!v) throw Error(where + ": " + column + " '" + text + "' is not an integer");
  return *v;
}

double DoubleField(const std::string& text, const std::string& where, const char* column) {
  const auto v = ParseDouble(text);
  if (!v || !std::isfinite(*v))
    throw Error(where + ": " + column + " '" + text + "' is not a number");
  return *v;
}

nlohmann::json LabelToJson(const Label& l, bool latest) {
  nlohmann::json j = {{"id", l.id},
                      {"kind", LabelKindName(l.kind)},
                      {"comparison", l.comparison},
                      {"pair", l.pair},
                      {"a_survey", l.a_survey},
                      {"a_seq", l.a_seq},
                      {"b_survey", l.b_survey},
                      {"b_seq", l.b_seq},
                      {"value", l.value},
                      {"seconds", l.seconds},
                      {"author", l.author},
                      {"created_at", l.created_at},
                      {"a_size", {l.a_width, l.a_height}},
                      {"b_size", {l.b_width, l.b_height}},
                      {"start_b_seq", l.start_b_seq},
                      {"latest", latest}};
  nlohmann::json points = nlohmann::json::array();
  for (const PointMatch& p : l.points)
    points.push_back({{"a", {p.a_x, p.a_y}}, {"b", {p.b_x, p.b_y}}});
  j["points"] = points;
  return j;
}

Label LabelFromJson(const nlohmann::json& j, const std::string& where) {
  Label l;
  const auto kind = ParseLabelKind(j.at("kind").get<std::string>());
  if (!kind) throw Error(where + ": kind '" + j.at("kind").get<std::string>() + "' is unknown");
  l.kind = *kind;
  l.id = j.at("id").get<int64_t>();
  l.comparison = j.at("comparison").get<int64_t>();
  l.pair = j.at("pair").get<int>();
  l.a_survey = j.at("a_survey").get<std::string>();
  l.a_seq = j.at("a_seq").get<seq_t>();
  l.b_survey = j.at("b_survey").get<std::string>();
  l.b_seq = j.at("b_seq").get<seq_t>();
  l.value = j.at("value").get<std::string>();
  l.seconds = j.at("seconds").get<double>();
  l.author = j.at("author").get<std::string>();
  l.created_at = j.at("created_at").get<std::string>();
  l.a_width = j.at("a_size").at(0).get<int>();
  l.a_height = j.at("a_size").at(1).get<int>();
  l.b_width = j.at("b_size").at(0).get<int>();
  l.b_height = j.at("b_size").at(1).get<int>();
  l.start_b_seq = j.at("start_b_seq").get<seq_t>();
  for (const auto& p : j.at("points")) {
    l.points.push_back({p.at("a").at(0).get<double>(), p.at("a").at(1).get<double>(),
                        p.at("b").at(0).get<double>(), p.at("b").at(1).get<double>()});
  }
  return l;
}

}  // namespace

std::string CsvField(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string CsvNumber(double value) {
  if (!std::isfinite(value)) return "";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::vector<CsvRow> ParseCsv(std::string_view text, const std::string& source) {
  std::vector<CsvRow> rows;
  CsvRow row;
  std::string field;
  bool quoted = false, field_started = false;
  int line = 1, quote_line = 0;
  row.line = 1;
  auto end_field = [&] {
    row.fields.push_back(field);
    field.clear();
    field_started = false;
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && !field_started) {
      quoted = field_started = true;
      quote_line = line;
    } else if (c == ',') {
      end_field();
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_field();
      if (!(row.fields.size() == 1 && row.fields[0].empty())) rows.push_back(row);
      row.fields.clear();
      row.line = ++line;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (quoted)
    throw Error(StringPrintf("%s:%d: unterminated quoted field", source.c_str(), quote_line));
  if (field_started || !row.fields.empty()) {
    end_field();
    rows.push_back(row);
  }
  return rows;
}

std::string LabelsToCsv(const std::vector<Label>& history) {
  const std::set<int64_t> latest = LatestIds(history);
  std::string out;
  for (int c = 0; c < kNumColumns; ++c) out += std::string(c ? "," : "") + kCsvColumns[c];
  out += '\n';
  for (const Label& l : history) {
    const std::string fields[kNumColumns] = {std::to_string(l.id),
                                             LabelKindName(l.kind),
                                             std::to_string(l.comparison),
                                             std::to_string(l.pair),
                                             CsvField(l.a_survey),
                                             std::to_string(l.a_seq),
                                             CsvField(l.b_survey),
                                             std::to_string(l.b_seq),
                                             CsvField(l.value),
                                             CsvNumber(l.seconds),
                                             CsvField(l.author),
                                             CsvField(l.created_at),
                                             std::to_string(l.a_width),
                                             std::to_string(l.a_height),
                                             std::to_string(l.b_width),
                                             std::to_string(l.b_height),
                                             std::to_string(l.start_b_seq),
                                             PointsToText(l.points),
                                             latest.count(l.id) ? "1" : "0"};
    for (int c = 0; c < kNumColumns; ++c) out += (c ? "," : "") + fields[c];
    out += '\n';
  }
  return out;
}

std::vector<Label> LabelsFromCsv(std::string_view text, const std::string& source) {
  const std::vector<CsvRow> rows = ParseCsv(text, source);
  if (rows.empty()) throw Error(source + ": empty (no header line)");
  for (int c = 0; c < kNumColumns; ++c) {
    if (static_cast<int>(rows[0].fields.size()) != kNumColumns ||
        rows[0].fields[c] != kCsvColumns[c]) {
      throw Error(source + ":1: header is not the labels.csv header (docs/labels.md)");
    }
  }
  std::vector<Label> labels;
  for (size_t r = 1; r < rows.size(); ++r) {
    const CsvRow& row = rows[r];
    const std::string where = source + ":" + std::to_string(row.line);
    if (static_cast<int>(row.fields.size()) != kNumColumns) {
      throw Error(where +
                  StringPrintf(": %zu fields, expected %d", row.fields.size(), kNumColumns));
    }
    const auto& f = row.fields;
    Label l;
    const auto kind = ParseLabelKind(f[1]);
    if (!kind) throw Error(where + ": kind '" + f[1] + "' is unknown");
    l.id = IntField(f[0], where, "id");
    l.kind = *kind;
    l.comparison = IntField(f[2], where, "comparison");
    l.pair = static_cast<int>(IntField(f[3], where, "pair"));
    l.a_survey = f[4];
    l.a_seq = IntField(f[5], where, "a_seq");
    l.b_survey = f[6];
    l.b_seq = IntField(f[7], where, "b_seq");
    l.value = f[8];
    l.seconds = DoubleField(f[9], where, "seconds");
    l.author = f[10];
    l.created_at = f[11];
    l.a_width = static_cast<int>(IntField(f[12], where, "a_width"));
    l.a_height = static_cast<int>(IntField(f[13], where, "a_height"));
    l.b_width = static_cast<int>(IntField(f[14], where, "b_width"));
    l.b_height = static_cast<int>(IntField(f[15], where, "b_height"));
    l.start_b_seq = IntField(f[16], where, "start_b_seq");
    l.points = PointsFromText(f[17], where);
    labels.push_back(std::move(l));
  }
  return labels;
}

std::string LabelsToJson(const std::vector<Label>& history) {
  const std::set<int64_t> latest = LatestIds(history);
  nlohmann::json labels = nlohmann::json::array();
  for (const Label& l : history) labels.push_back(LabelToJson(l, latest.count(l.id) > 0));
  const nlohmann::json doc = {{"format", "rivage-labels"}, {"version", 1}, {"labels", labels}};
  return doc.dump(1) + "\n";
}

std::vector<Label> LabelsFromJson(std::string_view text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(source + ": not JSON: " + e.what());
  }
  // Compared as JSON values: value() throws type_error on a key of another type (fuzzing).
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != "rivage-labels") {
    throw Error(source + ": not a rivage-labels document (\"format\")");
  }
  if (!doc.contains("version") || doc["version"] != 1) {
    throw Error(source + ": version " + doc.value("version", nlohmann::json()).dump() +
                " is not 1 (written by a newer Rivage?)");
  }
  std::vector<Label> labels;
  const auto found = doc.find("labels");
  if (found == doc.end() || !found->is_array())
    throw Error(source + ": no \"labels\" array");  // fuzzing found the uncaught out_of_range
  const auto& array = *found;
  for (size_t i = 0; i < array.size(); ++i) {
    const std::string where = source + ": labels[" + std::to_string(i) + "]";
    try {
      labels.push_back(LabelFromJson(array[i], where));
    } catch (const nlohmann::json::exception& e) {
      throw Error(where + ": " + e.what());
    }
  }
  return labels;
}

void WriteLabelsCsv(const std::string& path, const std::vector<Label>& history) {
  WriteTextFile(path, LabelsToCsv(history));
}
void WriteLabelsJson(const std::string& path, const std::vector<Label>& history) {
  WriteTextFile(path, LabelsToJson(history));
}
std::vector<Label> ReadLabelsCsv(const std::string& path) {
  return LabelsFromCsv(ReadTextFile(path), path);
}
std::vector<Label> ReadLabelsJson(const std::string& path) {
  return LabelsFromJson(ReadTextFile(path), path);
}

}  // namespace rivage::labels
