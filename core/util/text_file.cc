#include "core/util/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage {

std::string_view StripUtf8Bom(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  return text;
}

std::string ReadTextTable(const std::string& path, size_t max_line_bytes, size_t max_file_bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(path + ": cannot open: " + std::strerror(errno));
  struct stat st;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(path + ": not a regular file");
  }
  if (static_cast<unsigned long long>(st.st_size) > max_file_bytes) {
    ::close(fd);
    throw Error(StringPrintf("%s: %lld bytes, more than the %zu a table may have", path.c_str(),
                             static_cast<long long>(st.st_size), max_file_bytes));
  }
  std::string text;
  text.reserve(static_cast<size_t>(st.st_size));
  size_t line_start = 0;  // offset in text of the line being read
  int line = 1;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const std::string message = path + ": read error: " + std::strerror(errno);
      ::close(fd);
      throw Error(message);
    }
    if (n == 0) break;
    const size_t old_size = text.size();
    text.append(buffer, static_cast<size_t>(n));
    for (size_t i = old_size; i < text.size(); ++i) {
      if (text[i] != '\n') continue;
      line_start = i + 1;
      ++line;
    }
    const bool line_too_long = text.size() - line_start > max_line_bytes;
    if (line_too_long || text.size() > max_file_bytes) {  // the file may grow while read
      ::close(fd);
      throw Error(line_too_long
                      ? StringPrintf("%s:%d: line longer than %zu bytes: not a text table",
                                     path.c_str(), line, max_line_bytes)
                      : StringPrintf("%s: more than the %zu bytes a table may have", path.c_str(),
                                     max_file_bytes));
    }
  }
  ::close(fd);
  const std::string_view stripped = StripUtf8Bom(text);
  if (stripped.size() != text.size()) text.erase(0, text.size() - stripped.size());
  return text;
}

}  // namespace rivage
