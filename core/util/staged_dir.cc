#include "core/util/staged_dir.h"

#include <stdlib.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/util/error.h"
#include "core/util/file.h"

namespace rivage {
namespace {

namespace fs = std::filesystem;

// A new folder `<parent>/.<name>.<tag>-XXXXXX`.
std::string MakeSibling(const std::string& final_dir, const char* tag) {
  fs::path target = fs::path(final_dir).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string pattern =
      (parent / ("." + target.filename().string() + "." + tag + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr)
    throw Error(final_dir + ": cannot create a folder beside it: " + std::strerror(errno));
  // mkdtemp makes it private (0700); outputs are ordinary folders. (Not 0777 & ~umask:
  // reading the umask means setting it, which races with other threads creating files.)
  ::chmod(pattern.c_str(), 0755);
  return pattern;
}

}  // namespace

StagedDirectory::StagedDirectory(std::string final_dir) : final_(std::move(final_dir)) {
  if (fs::exists(final_) && !IsDirectory(final_))
    throw Error(final_ + ": exists and is not a folder");
  const fs::path parent = fs::path(final_).lexically_normal().parent_path();
  if (!parent.empty()) CreateDirectories(parent.string());
  staging_ = MakeSibling(final_, "tmp");
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string StagedDirectory::File(const std::string& name) const {
  return JoinPath(staging_, name);
}

void StagedDirectory::Commit() {
  RIVAGE_CHECK(!committed_, final_ + ": already committed");
  std::error_code ec;
  std::string old;
  if (fs::exists(final_)) {
    // rename() cannot replace a non-empty folder: move the old one aside first.
    old = MakeSibling(final_, "old");
    fs::remove(old, ec);
    fs::rename(final_, old, ec);
    if (ec) throw Error(final_ + ": cannot move the earlier folder aside: " + ec.message());
  }
  fs::rename(staging_, final_, ec);
  if (ec) {
    std::error_code restore;
    if (!old.empty()) fs::rename(old, final_, restore);
    throw Error(final_ + ": cannot move the new folder into place: " + ec.message());
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace rivage
