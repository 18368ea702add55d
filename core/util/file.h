#pragma once

#include <string>

namespace rivage {

// Reads a whole file; throws rivage::Error naming the file when it cannot be read.
std::string ReadTextFile(const std::string& path);
// Writes atomically (WriteFileAtomically: temporary file, fsync, rename) so a crash never
// leaves half a file.
void WriteTextFile(const std::string& path, const std::string& contents);
bool FileExists(const std::string& path);
bool IsDirectory(const std::string& path);
// Creates the directory and its parents; throws rivage::Error on failure.
void CreateDirectories(const std::string& path);
std::string JoinPath(const std::string& a, const std::string& b);

}  // namespace rivage
