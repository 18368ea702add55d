#pragma once

#include <string>

namespace rivage {

// Writes an output folder whole or not at all: files go into a fresh hidden folder beside
// `final_dir` (same file system, so the move is a rename), and Commit() puts it in place of
// `final_dir`, replacing an earlier folder of that name. Without Commit() (an error, a
// cancel) the destructor removes the staging folder, leaving `final_dir` as it was.
class StagedDirectory {
 public:
  // Throws rivage::Error naming the folder when the staging folder cannot be made, or when
  // `final_dir` exists and is not a folder.
  explicit StagedDirectory(std::string final_dir);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::string& path() const { return staging_; }  // where to write until Commit()
  std::string File(const std::string& name) const;
  // Throws rivage::Error when the folder cannot be moved into place.
  void Commit();

 private:
  std::string final_;
  std::string staging_;
  bool committed_ = false;
};

}  // namespace rivage
