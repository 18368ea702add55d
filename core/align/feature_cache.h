#pragma once

#include <map>
#include <string>

#include <opencv2/core/mat.hpp>

#include "core/survey/frame.h"

namespace rivage::align {

// Per-image features of one survey for one method and its options, kept on disk so a second
// alignment (or align-eval's next method run) reads them instead of decoding images again.
// The file holds the full key: a file made with other options is ignored and replaced.
class FeatureCache {
 public:
  // An empty path disables the cache (Find never hits, Save does nothing).
  FeatureCache(std::string path, std::string key);

  const cv::Mat* Find(seq_t seq) const;
  void Put(seq_t seq, const cv::Mat& feature);
  // Writes the file whole (temporary name + rename) when something was added; returns false
  // with *error set when it cannot be written (a read-only survey: the run goes on uncached).
  bool Save(std::string* error) const;
  size_t size() const { return entries_.size(); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string key_;
  std::map<seq_t, cv::Mat> entries_;
  bool dirty_ = false;
};

// <cache_dir or survey_root/cache/align>/<method>-<hash of the key (and, in a cache_dir,
// of the survey's folder)>.bin
std::string FeatureCachePath(const std::string& survey_root, const std::string& cache_dir,
                             const std::string& method, const std::string& key);

}  // namespace rivage::align
