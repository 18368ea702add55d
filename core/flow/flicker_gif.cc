#include "core/flow/flicker_gif.h"

#include <fstream>

#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

namespace rivage::flow {
namespace {

class BitWriter {
 public:
  void Put(int code, int bits) {
    buffer_ |= static_cast<uint32_t>(code) << count_;
    count_ += bits;
    while (count_ >= 8) {
      out_.push_back(static_cast<uint8_t>(buffer_ & 0xff));
      buffer_ >>= 8;
      count_ -= 8;
    }
  }
  std::vector<uint8_t> Finish() {
    if (count_ > 0) out_.push_back(static_cast<uint8_t>(buffer_ & 0xff));
    return std::move(out_);
  }

 private:
  std::vector<uint8_t> out_;
  uint32_t buffer_ = 0;
  int count_ = 0;
};

void Put16(std::ofstream& out, int v) {
  out.put(static_cast<char>(v & 0xff));
  out.put(static_cast<char>((v >> 8) & 0xff));
}

}  // namespace

std::vector<uint8_t> GifLzwEncode(const uint8_t* idx, size_t count) {
  constexpr int kMinBits = 8, kClear = 256, kEnd = 257, kMaxCode = 4095;
  // child[code * 256 + byte]: the code of string(code) + byte, or 0 when not in the table.
  std::vector<uint16_t> child(static_cast<size_t>(kMaxCode + 1) * 256, 0);
  BitWriter bits;
  int code_size = kMinBits + 1;
  int last_code = kEnd;
  bits.Put(kClear, code_size);
  if (count == 0) {
    bits.Put(kEnd, code_size);
    return bits.Finish();
  }
  int prefix = idx[0];
  for (size_t i = 1; i < count; ++i) {
    const int c = idx[i];
    const int next = child[static_cast<size_t>(prefix) * 256 + c];
    if (next != 0) {
      prefix = next;
      continue;
    }
    bits.Put(prefix, code_size);
    child[static_cast<size_t>(prefix) * 256 + c] = static_cast<uint16_t>(++last_code);
    // The decoder lags one entry behind, so widen once the newest code needs the extra bit.
    if (last_code >= (1 << code_size) && code_size < 12) ++code_size;
    if (last_code == kMaxCode) {
      bits.Put(kClear, code_size);
      std::fill(child.begin(), child.end(), 0);
      code_size = kMinBits + 1;
      last_code = kEnd;
    }
    prefix = c;
  }
  bits.Put(prefix, code_size);
  bits.Put(kEnd, code_size);
  return bits.Finish();
}

void WriteFlickerGif(const std::string& path, const std::vector<cv::Mat>& frames, int delay_cs) {
  RIVAGE_CHECK(!frames.empty(), path + ": no frames for the GIF");
  const int w = frames[0].cols, h = frames[0].rows;
  RIVAGE_CHECK(w > 0 && h > 0 && w < 65536 && h < 65536, path + ": bad GIF size");
  std::ofstream out(path, std::ios::binary);
  RIVAGE_CHECK(out.good(), path + ": cannot open for writing");
  out.write("GIF89a", 6);
  Put16(out, w);
  Put16(out, h);
  out.put(static_cast<char>(0xF7));  // global 256-entry colour table, 8-bit resolution
  out.put(0);
  out.put(0);
  for (int i = 0; i < 256; ++i) {
    for (int k = 0; k < 3; ++k) out.put(static_cast<char>(i));
  }
  // NETSCAPE2.0 application extension: loop forever.
  const char loop[] = {'\x21', '\xFF', '\x0B', 'N', 'E',    'T',    'S',    'C',    'A',   'P',
                       'E',    '2',    '.',    '0', '\x03', '\x01', '\x00', '\x00', '\x00'};
  out.write(loop, sizeof(loop));
  for (const cv::Mat& frame : frames) {
    RIVAGE_CHECK(frame.cols == w && frame.rows == h && frame.depth() == CV_8U,
                 path + ": GIF frames must be 8-bit and the same size");
    cv::Mat gray;
    if (frame.channels() == 3) {
      cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    } else {
      gray = frame.isContinuous() ? frame : frame.clone();
    }
    if (!gray.isContinuous()) gray = gray.clone();
    const char gce[] = {'\x21', '\xF9', '\x04', '\x00'};
    out.write(gce, sizeof(gce));
    Put16(out, delay_cs);
    out.put(0);
    out.put(0);
    out.put(0x2C);
    Put16(out, 0);
    Put16(out, 0);
    Put16(out, w);
    Put16(out, h);
    out.put(0);
    out.put(8);
    const std::vector<uint8_t> data =
        GifLzwEncode(gray.ptr<uint8_t>(0), static_cast<size_t>(w) * h);
    for (size_t i = 0; i < data.size(); i += 255) {
      const size_t n = std::min<size_t>(255, data.size() - i);
      out.put(static_cast<char>(n));
      out.write(reinterpret_cast<const char*>(data.data() + i), static_cast<std::streamsize>(n));
    }
    out.put(0);
  }
  out.put(0x3B);
  RIVAGE_CHECK(out.good(), path + ": write failed");
}

}  // namespace rivage::flow
