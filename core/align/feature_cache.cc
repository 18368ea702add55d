#include "core/align/feature_cache.h"

#include <cstdint>
#include <cstring>

#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/text.h"

namespace rivage::align {
namespace {

constexpr char kMagic[8] = {'R', 'V', 'A', 'F', 'C', '1', '\n', '\0'};

template <typename T>
void Append(std::string* out, T value) {
  out->append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// Reads a T at *pos; false when the file is too short (a truncated cache is ignored).
template <typename T>
bool Take(const std::string& in, size_t* pos, T* value) {
  if (*pos + sizeof(T) > in.size()) return false;
  std::memcpy(value, in.data() + *pos, sizeof(T));
  *pos += sizeof(T);
  return true;
}

uint64_t Fnv1a(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

FeatureCache::FeatureCache(std::string path, std::string key)
    : path_(std::move(path)), key_(std::move(key)) {
  if (path_.empty() || !FileExists(path_)) return;
  std::string in;
  try {
    in = ReadTextFile(path_);
  } catch (const Error&) {
    return;  // unreadable: computed again, and replaced
  }
  size_t pos = 0;
  char magic[8];
  uint32_t key_size = 0;
  uint64_t count = 0;
  if (!Take(in, &pos, &magic) || std::memcmp(magic, kMagic, 8) != 0) return;
  if (!Take(in, &pos, &key_size) || pos + key_size > in.size()) return;
  if (in.compare(pos, key_size, key_) != 0 || key_size != key_.size()) return;
  pos += key_size;
  if (!Take(in, &pos, &count)) return;
  std::map<seq_t, cv::Mat> entries;
  for (uint64_t k = 0; k < count; ++k) {
    int64_t seq = 0;
    int32_t type = 0, rows = 0, cols = 0;
    if (!Take(in, &pos, &seq) || !Take(in, &pos, &type) || !Take(in, &pos, &rows) ||
        !Take(in, &pos, &cols) || rows < 0 || cols < 0)
      return;
    cv::Mat m(rows, cols, type);
    const size_t bytes = m.total() * m.elemSize();
    if (pos + bytes > in.size()) return;
    if (bytes) std::memcpy(m.data, in.data() + pos, bytes);
    pos += bytes;
    entries[seq] = m;
  }
  entries_ = std::move(entries);
}

const cv::Mat* FeatureCache::Find(seq_t seq) const {
  const auto it = entries_.find(seq);
  return it == entries_.end() ? nullptr : &it->second;
}

void FeatureCache::Put(seq_t seq, const cv::Mat& feature) {
  if (path_.empty()) return;
  entries_[seq] = feature.isContinuous() ? feature : feature.clone();
  dirty_ = true;
}

bool FeatureCache::Save(std::string* error) const {
  if (path_.empty() || !dirty_) return true;
  std::string out(kMagic, 8);
  Append(&out, static_cast<uint32_t>(key_.size()));
  out += key_;
  Append(&out, static_cast<uint64_t>(entries_.size()));
  for (const auto& [seq, m] : entries_) {
    Append(&out, static_cast<int64_t>(seq));
    Append(&out, static_cast<int32_t>(m.type()));
    Append(&out, static_cast<int32_t>(m.rows));
    Append(&out, static_cast<int32_t>(m.cols));
    out.append(reinterpret_cast<const char*>(m.data), m.total() * m.elemSize());
  }
  try {
    CreateDirectories(path_.substr(0, path_.rfind('/')));
    WriteTextFile(path_, out);
  } catch (const Error& e) {
    if (error) *error = e.what();
    return false;
  }
  return true;
}

std::string FeatureCachePath(const std::string& survey_root, const std::string& cache_dir,
                             const std::string& method, const std::string& key) {
  // A shared cache folder holds several surveys: their folders then enter the name.
  const std::string dir = cache_dir.empty() ? JoinPath(survey_root, "cache/align") : cache_dir;
  const uint64_t hash = Fnv1a(cache_dir.empty() ? key : key + "|" + survey_root);
  return JoinPath(
      dir, StringPrintf("%s-%016llx.bin", method.c_str(), static_cast<unsigned long long>(hash)));
}

}  // namespace rivage::align
