#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rivage {

// Outputs written whole or not at all (docs/robustness.md). A reader never sees half a file
// under its final name, nor a folder that mixes two runs.

// Writes `contents` to `path` through a temporary file in the same folder: write, fsync,
// rename over `path`, fsync the folder. Throws rivage::Error naming `path`; on failure the
// old file, if any, is untouched and no temporary is left.
void WriteFileAtomically(const std::string& path, std::string_view contents);

// For writers that take a path (images, .flo): they write temp_path(), which keeps the final
// name's extension; Commit() fsyncs it and renames it to path(). Destroyed before Commit(),
// the temporary is removed.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }
  void Commit();

 private:
  std::string path_;
  std::string temp_path_;
  bool committed_ = false;
};

// The file an OutputFolder writes last, holding the name of the command that made the folder:
// a folder with it is complete and may be replaced by the same command.
inline constexpr char kOutputCompleteMarker[] = ".rivage-complete";

// The command recorded by the marker in `dir`, empty when there is none.
std::string OutputFolderCreator(const std::string& dir);

// A folder of outputs as a transaction: the outputs are written under staging(), a hidden
// sibling of the final folder; Commit() writes the marker, syncs, and swaps the staging folder
// into place atomically (the previous output, if any, is removed). Destroyed before Commit()
// (failure, cancellation), the staging folder and any parent folder it created are removed.
// A staging folder left by a killed process is removed by the next OutputFolder of that name.
class OutputFolder {
 public:
  // `command` names the writer ("register"). Throws rivage::Error when `path` exists and is
  // not a folder, or holds files that are not a complete output of `command` and `replace`
  // is false (the command's --force).
  OutputFolder(std::string path, std::string command, bool replace = false);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::string& path() const { return path_; }
  const std::string& staging() const { return staging_; }
  // JoinPath(staging(), name).
  std::string File(const std::string& name) const;
  // Writes File(name) plainly: no temporary, no fsync of its own. The staging folder is this
  // process's alone until Commit(), which makes all of it durable before the swap (every
  // file's writeback at once, then one journal commit for them all), so WriteFileAtomically's
  // two fsyncs would be spent twice (2-15 ms a file on this project's VMs). Throws
  // rivage::Error naming the file.
  void WriteFile(const std::string& name, std::string_view contents) const;
  void Commit();

 private:
  void Abort() noexcept;

  std::string path_;
  std::string command_;
  std::string staging_;
  std::vector<std::string> created_parents_;  // deepest first
  bool committed_ = false;
};

}  // namespace rivage
