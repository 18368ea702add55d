// Writes an image resized as `rivage-cli register --size WxH` resizes it (area interpolation),
// so that another program (bench/siftflow_vs_original.sh: the original SIFT Flow release) can
// be given exactly the pixels Rivage registers.
//   resize_image IN OUT.png WxH
#include <cstdio>
#include <exception>
#include <optional>
#include <string>

#include "core/flow/flow_tools.h"
#include "core/util/image_io.h"
#include "core/util/text.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: resize_image IN OUT.png WxH\n");
    return 2;
  }
  const std::string size = argv[3];
  const size_t x = size.find('x');
  const auto w = x == std::string::npos ? std::nullopt : rivage::ParseInteger(size.substr(0, x));
  const auto h = x == std::string::npos ? std::nullopt : rivage::ParseInteger(size.substr(x + 1));
  if (!w || !h || *w < 1 || *h < 1) {
    std::fprintf(stderr, "resize_image: '%s' is not WxH\n", argv[3]);
    return 2;
  }
  try {
    const cv::Mat image = rivage::ReadImage(argv[1], rivage::ImageMode::kColor);
    rivage::WriteImage(argv[2],
                       rivage::flow::ResizeArea(image, static_cast<int>(*w), static_cast<int>(*h)));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "resize_image: %s\n", e.what());
    return 3;
  }
  return 0;
}
