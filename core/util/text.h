#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rivage {

std::string_view Trim(std::string_view text);
// Splits on `separator`, keeping empty fields; fields are trimmed.
void SplitFields(std::string_view line, char separator, std::vector<std::string_view>* fields);
// Parses the whole field as a double (leading/trailing spaces allowed). "nan" and "inf" parse
// (callers decide whether they are acceptable); anything else unparsable gives nullopt.
std::optional<double> ParseDouble(std::string_view field);
std::optional<long long> ParseInteger(std::string_view field);
std::string ToLower(std::string_view text);
bool StartsWith(std::string_view text, std::string_view prefix);
bool EndsWith(std::string_view text, std::string_view suffix);
// Calls fn(line, line_number) for each line of `text`: 1-based numbers, the '\n' and a
// trailing '\r' removed; a last line without '\n' counts too.
template <typename LineFn>
void ForEachLine(std::string_view text, LineFn&& fn) {
  int line_number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    fn(line, ++line_number);
  }
}

// printf-style formatting into a std::string.
std::string StringPrintf(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace rivage
