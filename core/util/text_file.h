#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rivage {

// Limits for text tables (CSV, `key = value` files). Real rows are a few hundred bytes; a
// longer line means a binary or corrupt file, found after reading that much, not the file.
inline constexpr size_t kMaxTableLineBytes = size_t{1} << 16;
inline constexpr size_t kMaxTableFileBytes = size_t{1} << 30;

// Reads a text table whole, streaming, so that a runaway input is refused early: a line longer
// than max_line_bytes or a file larger than max_file_bytes throws rivage::Error naming the
// file (and the line). A UTF-8 byte order mark at the start is dropped.
std::string ReadTextTable(const std::string& path, size_t max_line_bytes = kMaxTableLineBytes,
                          size_t max_file_bytes = kMaxTableFileBytes);

// `text` without a leading UTF-8 byte order mark (spreadsheets write one before the header).
std::string_view StripUtf8Bom(std::string_view text);

}  // namespace rivage
