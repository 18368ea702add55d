#include "core/flow/flicker_gif.h"

#include <fstream>
#include <iterator>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "core/util/error.h"

namespace rivage {
namespace {

// A plain GIF LZW decoder (minimum code size 8), written from the GIF89a spec, to check the
// encoder by round trip.
std::vector<uint8_t> Decode(const std::vector<uint8_t>& data) {
  std::vector<std::vector<uint8_t>> table;
  auto reset = [&] {
    table.assign(258, {});
    for (int i = 0; i < 256; ++i) table[i] = {static_cast<uint8_t>(i)};
  };
  reset();
  std::vector<uint8_t> out;
  size_t bitpos = 0;
  int size = 9, prev = -1;
  auto read = [&]() {
    int code = 0;
    for (int i = 0; i < size; ++i, ++bitpos)
      code |= ((data.at(bitpos / 8) >> (bitpos % 8)) & 1) << i;
    return code;
  };
  while (true) {
    const int code = read();
    if (code == 256) {
      reset();
      size = 9;
      prev = -1;
      continue;
    }
    if (code == 257) break;
    std::vector<uint8_t> entry;
    if (code < static_cast<int>(table.size())) {
      entry = table[code];
      if (prev >= 0) {
        std::vector<uint8_t> add = table[prev];
        add.push_back(entry[0]);
        table.push_back(add);
      }
    } else {  // the KwKwK case
      entry = table.at(prev);
      entry.push_back(entry[0]);
      table.push_back(entry);
    }
    out.insert(out.end(), entry.begin(), entry.end());
    prev = code;
    if (table.size() == (1u << size) && size < 12) ++size;
  }
  return out;
}

TEST(FlickerGif, LzwRoundTrip) {
  std::mt19937 rng(3);
  for (const size_t n : {size_t{0}, size_t{1}, size_t{700}, size_t{100000}}) {
    std::vector<uint8_t> in(n);
    // Runs and noise: exercises long strings, code-size growth and table resets.
    for (size_t i = 0; i < n; ++i)
      in[i] = (i / 300) % 2 ? static_cast<uint8_t>(rng() % 256) : static_cast<uint8_t>(i / 1000);
    EXPECT_EQ(Decode(flow::GifLzwEncode(in.data(), in.size())), in) << n;
  }
}

TEST(FlickerGif, WritesALoopingTwoFrameGif) {
  cv::Mat a(30, 40, CV_8U), b(30, 40, CV_8UC3, cv::Scalar(10, 200, 30));
  cv::randu(a, 0, 256);
  const std::string path = ::testing::TempDir() + "/flicker.gif";
  flow::WriteFlickerGif(path, {a, b}, 50);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(bytes.size(), 800u);
  EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
  EXPECT_EQ(static_cast<uint8_t>(bytes[6]), 40);
  EXPECT_EQ(static_cast<uint8_t>(bytes[8]), 30);
  EXPECT_NE(bytes.find("NETSCAPE2.0"), std::string::npos);
  EXPECT_EQ(bytes.back(), '\x3B');
  // Two image descriptors follow two graphic-control extensions.
  size_t frames = 0;
  for (size_t pos = 0; (pos = bytes.find("\x21\xF9\x04", pos)) != std::string::npos; ++pos)
    ++frames;
  EXPECT_EQ(frames, 2u);
  EXPECT_THROW(flow::WriteFlickerGif(path, {a, cv::Mat(10, 10, CV_8U)}), Error);
}

}  // namespace
}  // namespace rivage
