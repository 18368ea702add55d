#include "core/flow/flo_io.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

#include "core/util/error.h"

namespace rivage::flow {
namespace {

constexpr float kFloMagic = 202021.25f;
// Guards against absurd headers before allocating.
constexpr int64_t kMaxFloPixels = int64_t{1} << 28;

}  // namespace

void WriteFlo(const std::string& path, const cv::Mat& flow) {
  RIVAGE_CHECK(flow.type() == CV_32FC2 && !flow.empty(),
               path + ": flow must be a non-empty CV_32FC2 image");
  std::ofstream out(path, std::ios::binary);
  RIVAGE_CHECK(out.good(), path + ": cannot open for writing");
  const int32_t w = flow.cols, h = flow.rows;
  out.write(reinterpret_cast<const char*>(&kFloMagic), 4);
  out.write(reinterpret_cast<const char*>(&w), 4);
  out.write(reinterpret_cast<const char*>(&h), 4);
  // One write for a continuous image (a row at a time cost a system call per row).
  if (flow.isContinuous()) {
    out.write(reinterpret_cast<const char*>(flow.ptr<float>(0)), 8 * flow.total());
  } else {
    for (int y = 0; y < h; ++y)
      out.write(reinterpret_cast<const char*>(flow.ptr<float>(y)), 8 * static_cast<size_t>(w));
  }
  out.close();  // a full disk shows at the last flush
  RIVAGE_CHECK(!out.fail(), path + ": write failed");
}

cv::Mat ReadFlo(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  RIVAGE_CHECK(in.good(), path + ": cannot open .flo file");
  return ReadFlo(in, path);
}

cv::Mat ReadFlo(std::istream& in, const std::string& name) {
  float magic = 0;
  int32_t w = 0, h = 0;
  in.read(reinterpret_cast<char*>(&magic), 4);
  in.read(reinterpret_cast<char*>(&w), 4);
  in.read(reinterpret_cast<char*>(&h), 4);
  RIVAGE_CHECK(in.good(), name + ": truncated .flo header");
  RIVAGE_CHECK(magic == kFloMagic, name + ": not a Middlebury .flo file (bad magic number)");
  RIVAGE_CHECK(w > 0 && h > 0 && int64_t{w} * h <= kMaxFloPixels,
               name + ": invalid .flo size " + std::to_string(w) + "x" + std::to_string(h));
  const std::string truncated = name + ": truncated .flo data (expected " + std::to_string(w) +
                                "x" + std::to_string(h) + " vectors)";
  // A short file is refused before allocating what its header claims (a 12-byte header may
  // claim 2 GB); streams that cannot seek are checked after reading.
  const std::streampos data_start = in.tellg();
  if (data_start != std::streampos(-1) && in.seekg(0, std::ios::end)) {
    const std::streamoff available = in.tellg() - data_start;
    RIVAGE_CHECK(available >= 8 * int64_t{w} * h, truncated);
    in.seekg(data_start);
  }
  in.clear();
  cv::Mat flow(h, w, CV_32FC2);
  for (int y = 0; y < h; ++y)
    in.read(reinterpret_cast<char*>(flow.ptr<float>(y)), 8 * static_cast<size_t>(w));
  RIVAGE_CHECK(in.good(), truncated);
  return flow;
}

}  // namespace rivage::flow
