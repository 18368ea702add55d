#pragma once

// Shared by the libFuzzer targets: the readers under test take files and folders, so each
// input is written into a private folder first (removed at exit).
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace rivage::fuzz {

// A folder of this process, created on first use.
inline const std::string& WorkDir() {
  static const std::string dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "rivage-fuzz-XXXXXX").string();
    std::string made = ::mkdtemp(pattern.data()) ? pattern : std::string("/tmp");
    static const std::string keep = made;
    std::atexit([] {
      std::error_code ec;
      if (keep != "/tmp") std::filesystem::remove_all(keep, ec);
    });
    return made;
  }();
  return dir;
}

// Writes bytes to WorkDir()/name (creating folders) and returns the path.
inline std::string WriteInput(const std::string& name, std::string_view bytes) {
  const std::filesystem::path p = std::filesystem::path(WorkDir()) / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size());
  return p.string();
}

// Splits one input into `n` files' contents at the separator line "#---\n" (missing parts
// are empty), so a target can fuzz a reader of several files with one input.
inline std::vector<std::string_view> SplitParts(const uint8_t* data, size_t size, size_t n) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  std::vector<std::string_view> parts;
  constexpr std::string_view kSeparator = "#---\n";
  while (parts.size() + 1 < n) {
    const size_t at = rest.find(kSeparator);
    if (at == std::string_view::npos) break;
    parts.push_back(rest.substr(0, at));
    rest.remove_prefix(at + kSeparator.size());
  }
  parts.push_back(rest);
  parts.resize(n);
  return parts;
}

}  // namespace rivage::fuzz
