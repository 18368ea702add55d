#include "core/sim/flo_io.h"

#include <cstdint>
#include <cstring>
#include <fstream>

#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::sim {

void WriteFlo(const std::string& path, const cv::Mat& flow) {
  RIVAGE_CHECK(flow.type() == CV_32FC2, path + ": flow must be CV_32FC2");
  std::ofstream out(path, std::ios::binary);
  if (!out) throw Error(path + ": cannot write");
  const float magic = 202021.25f;
  const int32_t w = flow.cols, h = flow.rows;
  out.write(reinterpret_cast<const char*>(&magic), 4);
  out.write(reinterpret_cast<const char*>(&w), 4);
  out.write(reinterpret_cast<const char*>(&h), 4);
  for (int y = 0; y < h; ++y)
    out.write(reinterpret_cast<const char*>(flow.ptr<float>(y)), 8 * static_cast<size_t>(w));
  if (!out) throw Error(path + ": write failed");
}

cv::Mat ReadFlo(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read");
  float magic = 0;
  int32_t w = 0, h = 0;
  in.read(reinterpret_cast<char*>(&magic), 4);
  in.read(reinterpret_cast<char*>(&w), 4);
  in.read(reinterpret_cast<char*>(&h), 4);
  if (!in || magic != 202021.25f) throw Error(path + ": not a Middlebury .flo file (bad magic)");
  if (w <= 0 || h <= 0 || w > 100000 || h > 100000)
    throw Error(StringPrintf("%s: implausible size %d x %d", path.c_str(), w, h));
  cv::Mat flow(h, w, CV_32FC2);
  for (int y = 0; y < h; ++y)
    in.read(reinterpret_cast<char*>(flow.ptr<float>(y)), 8 * static_cast<size_t>(w));
  if (!in)
    throw Error(StringPrintf("%s: truncated (expected %d x %d flow vectors)", path.c_str(), w, h));
  return flow;
}

}  // namespace rivage::sim
