#include "core/util/atomic_output.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/util/error.h"
#include "core/util/file.h"

namespace rivage {
namespace {

namespace fs = std::filesystem;

std::atomic<int> temp_counter{0};

std::string ErrnoText() { return std::strerror(errno); }

// "a/b/c" -> {"a/b", "c"}; "c" -> {".", "c"}. Trailing slashes are ignored.
void SplitPath(std::string path, std::string* dir, std::string* name) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  const size_t slash = path.rfind('/');
  if (slash == std::string::npos) {
    *dir = ".";
    *name = path;
  } else {
    *dir = slash == 0 ? "/" : path.substr(0, slash);
    *name = path.substr(slash + 1);
  }
}

// A name in the same folder (so the rename is atomic), hidden, unique in this process and
// across processes, ending with the final name (so writers that go by the extension work).
std::string TempSibling(const std::string& path, const char* kind) {
  std::string dir, name;
  SplitPath(path, &dir, &name);
  return JoinPath(dir, "." + std::string(kind) + "-" + std::to_string(::getpid()) + "-" +
                           std::to_string(temp_counter++) + "-" + name);
}

void SyncPath(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (directory ? O_DIRECTORY : 0));
  if (fd < 0) throw Error(path + ": cannot open to sync: " + ErrnoText());
  const int rc = ::fsync(fd);
  const int saved = errno;
  ::close(fd);
  // Some file systems cannot sync a folder (EINVAL); the data itself was synced.
  if (rc != 0 && !(directory && saved == EINVAL)) {
    errno = saved;
    throw Error(path + ": cannot sync: " + ErrnoText());
  }
}

std::string ParentOf(const std::string& path) {
  std::string dir, name;
  SplitPath(path, &dir, &name);
  return dir;
}

bool IsProcessAlive(long pid) { return pid > 0 && (::kill(pid, 0) == 0 || errno == EPERM); }

// Writes all of `contents` to `fd`, retrying interrupted writes; false (errno set) on error.
bool WriteAll(int fd, std::string_view contents) {
  size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// Makes every file and folder below `root` durable: each file's writeback started at once
// (sync_file_range), then waited for and fdatasync'd, then each folder fsync'd. Once the
// writebacks are done, the first fdatasync's journal commit holds every file's blocks (ext4):
// the others find nothing left to commit. Unlike syncfs, it does not wait for what other
// processes wrote to the same file system (the original release's 600 kB flow, written just
// before register in bench/siftflow_vs_original.sh, added 0.6-1.8 ms to its commit).
// Files in batches, to bound the open descriptors (a survey export writes hundreds).
void SyncTree(const std::string& root) {
  std::vector<std::string> files, folders{root};
  std::error_code ec;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    if (ec) break;
    if (fs::is_directory(st)) {
      folders.push_back(it->path().string());
    } else if (fs::is_regular_file(st)) {
      files.push_back(it->path().string());
    }
  }
  if (ec) throw Error(root + ": cannot list the outputs to sync: " + ec.message());
  constexpr size_t kBatch = 256;
  for (size_t b = 0; b < files.size(); b += kBatch) {
    std::vector<int> fds;
    const size_t e = std::min(files.size(), b + kBatch);
    auto close_all = [&] {
      for (int fd : fds) ::close(fd);
    };
    for (size_t i = b; i < e; ++i) {
      const int fd = ::open(files[i].c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0) {
        const std::string message = files[i] + ": cannot open to sync: " + ErrnoText();
        close_all();
        throw Error(message);
      }
      ::sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);  // a hint: fdatasync below decides
      fds.push_back(fd);
    }
    for (size_t i = b; i < e; ++i) {
      if (::fdatasync(fds[i - b]) != 0) {
        const std::string message = files[i] + ": cannot sync: " + ErrnoText();
        close_all();
        throw Error(message);
      }
    }
    close_all();
  }
  for (const std::string& folder : folders) SyncPath(folder, true);
}

}  // namespace

void WriteFileAtomically(const std::string& path, std::string_view contents) {
  const std::string temp = TempSibling(path, "tmp");
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path + ": cannot write: " + ErrnoText());
  auto fail = [&](const std::string& what) {
    const std::string message = path + ": " + what + ": " + ErrnoText();
    ::close(fd);
    ::unlink(temp.c_str());
    throw Error(message);
  };
  if (!WriteAll(fd, contents)) fail("write error");
  if (::fsync(fd) != 0) fail("cannot sync");
  if (::close(fd) != 0) {
    const std::string message = path + ": write error: " + ErrnoText();
    ::unlink(temp.c_str());
    throw Error(message);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string message = path + ": cannot replace: " + ErrnoText();
    ::unlink(temp.c_str());
    throw Error(message);
  }
  SyncPath(ParentOf(path), true);
}

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temp_path_(TempSibling(path_, "tmp")) {}

AtomicFile::~AtomicFile() {
  if (!committed_) ::unlink(temp_path_.c_str());
}

void AtomicFile::Commit() {
  if (!FileExists(temp_path_)) throw Error(path_ + ": was not written");
  SyncPath(temp_path_, false);
  if (::rename(temp_path_.c_str(), path_.c_str()) != 0)
    throw Error(path_ + ": cannot replace: " + ErrnoText());
  committed_ = true;
  SyncPath(ParentOf(path_), true);
}

std::string OutputFolderCreator(const std::string& dir) {
  const std::string marker = JoinPath(dir, kOutputCompleteMarker);
  if (!FileExists(marker)) return {};
  std::string text;
  try {
    text = ReadTextFile(marker);
  } catch (const Error&) {
    return {};
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

OutputFolder::OutputFolder(std::string path, std::string command, bool replace)
    : command_(std::move(command)) {
  std::string parent, name;
  SplitPath(path, &parent, &name);
  if (name.empty() || name == "." || name == ".." || name == "/")
    throw Error("output folder '" + path + "': give a folder name, not '" + name + "'");
  path_ = JoinPath(parent, name);

  struct stat st;
  if (::lstat(path_.c_str(), &st) == 0) {
    if (!S_ISDIR(st.st_mode)) throw Error(path_ + ": exists and is not a folder");
    std::error_code ec;
    const bool empty = fs::is_empty(path_, ec);
    if (ec) throw Error(path_ + ": cannot read: " + ec.message());
    if (!empty && !replace && OutputFolderCreator(path_) != command_) {
      throw Error(path_ + ": holds files that " + command_ +
                  " did not write; not replacing them (--force replaces the whole folder)");
    }
  } else if (errno != ENOENT) {
    throw Error(path_ + ": " + ErrnoText());
  }

  // Create the missing parents, remembering them so that a failure removes them again.
  std::vector<std::string> missing;
  for (std::string p = parent; !p.empty() && p != "/" && p != ".";) {
    if (::lstat(p.c_str(), &st) == 0) {
      if (!S_ISDIR(st.st_mode)) throw Error(p + ": exists and is not a folder");
      break;
    }
    missing.push_back(p);
    const std::string up = ParentOf(p);
    if (up == p) break;
    p = up;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0755) != 0 && errno != EEXIST) {
      const std::string message = *it + ": cannot create folder: " + ErrnoText();
      Abort();
      throw Error(message);
    }
    created_parents_.insert(created_parents_.begin(), *it);
  }

  // Staging folders of processes that died (kill -9, power cut) are garbage.
  const std::string prefix = "." + name + ".partial-";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const std::string entry_name = entry.path().filename().string();
    if (entry_name.compare(0, prefix.size(), prefix) != 0) continue;
    const long pid = std::atol(entry_name.c_str() + prefix.size());
    if (!IsProcessAlive(pid)) fs::remove_all(entry.path(), ec);
  }

  staging_ =
      JoinPath(parent, prefix + std::to_string(::getpid()) + "-" + std::to_string(temp_counter++));
  if (::mkdir(staging_.c_str(), 0755) != 0) {
    const std::string message = path_ + ": cannot create a folder beside it: " + ErrnoText();
    staging_.clear();
    Abort();
    throw Error(message);
  }
}

OutputFolder::~OutputFolder() {
  if (!committed_) Abort();
}

std::string OutputFolder::File(const std::string& name) const { return JoinPath(staging_, name); }

void OutputFolder::WriteFile(const std::string& name, std::string_view contents) const {
  const std::string path = File(name);
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path + ": cannot write: " + ErrnoText());
  if (!WriteAll(fd, contents)) {
    const std::string message = path + ": write error: " + ErrnoText();
    ::close(fd);
    throw Error(message);
  }
  if (::close(fd) != 0) throw Error(path + ": write error: " + ErrnoText());
}

void OutputFolder::Commit() {
  if (committed_) throw Error(path_ + ": committed twice");
  // Last, so that a folder with the marker holds every output; the sync below covers it.
  WriteFile(kOutputCompleteMarker, command_ + "\n");
  SyncTree(staging_);

  struct stat st;
  if (::lstat(path_.c_str(), &st) == 0) {
    // Swap both names in one step: a reader sees the old output or the new, never neither.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
        throw Error(path_ + ": cannot replace: " + ErrnoText());
      // A file system without the exchange: move the old one aside first.
      const std::string old = staging_ + ".old";
      if (::rename(path_.c_str(), old.c_str()) != 0)
        throw Error(path_ + ": cannot replace: " + ErrnoText());
      if (::rename(staging_.c_str(), path_.c_str()) != 0) {
        const std::string message = path_ + ": cannot replace: " + ErrnoText();
        ::rename(old.c_str(), path_.c_str());
        throw Error(message);
      }
      std::error_code ec;
      fs::remove_all(old, ec);
    }
    committed_ = true;
    std::error_code ec;
    fs::remove_all(staging_, ec);  // now the previous output
  } else {
    if (::rename(staging_.c_str(), path_.c_str()) != 0)
      throw Error(path_ + ": cannot create: " + ErrnoText());
    committed_ = true;
  }
  SyncPath(ParentOf(path_), true);
}

void OutputFolder::Abort() noexcept {
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  for (const std::string& p : created_parents_) ::rmdir(p.c_str());  // only when empty
}

}  // namespace rivage
