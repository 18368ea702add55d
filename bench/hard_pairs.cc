// Writes the hard pairs of docs/benchmarks.md ("Against the original release"): photos at
// 320x240 warped by homographies about their centre under other light (the tests' WarpPair and
// ViewChange, tests/core/flow/test_images.h), as NAME_a.png, NAME_b.png and the true flow
// NAME_truth.flo, so that the original release and Rivage register the same pixels.
//   hard_pairs OUT_DIR [SOURCE_DIR]   (SOURCE_DIR: the project root, for the Symphony frame)
#include <cstdio>
#include <exception>
#include <string>

#include "core/flow/flo_io.h"
#include "core/flow/flow_tools.h"
#include "core/util/image_io.h"
#include "tests/core/flow/test_images.h"

namespace {

struct Spec {
  const char* name;
  const char* path;  // under opencv-doc's data, or under SOURCE_DIR when it starts with '@'
  double degrees, scale, px, py, tx, gain, gamma, offset;
};

// The table's rows, in its order (graffiti and aloe come with their own truth).
constexpr Spec kSpecs[] = {
    {"lake", "@resources/data/symphony-sample/140106/0005/0785.jpg", 10, 1.15, 4e-4, 0, 0, 0.8, 1.2,
     10},
    {"building", "building.jpg", -15, 0.85, 0, 6e-4, 0, 1.2, 0.8, -10},
    {"home", "home.jpg", 20, 1.0, -5e-4, 0, 0, 0.7, 1.0, 30},
    {"aero", "aero1.jpg", 5, 1.3, 0, -5e-4, 10, 1.1, 1.3, 0},
    {"leuven", "leuvenA.jpg", -8, 1.2, 8e-4, 0, 0, 0.9, 1.5, 5},
    {"fruits", "fruits.jpg", 30, 0.9, 0, 0, 0, 1.0, 0.7, 0},
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: hard_pairs OUT_DIR [SOURCE_DIR]\n");
    return 2;
  }
  const std::string out = argv[1], source = argc > 2 ? argv[2] : ".";
  const std::string data = "/usr/share/doc/opencv-doc/examples/data/";
  try {
    for (const Spec& s : kSpecs) {
      const std::string path = s.path[0] == '@' ? source + "/" + (s.path + 1) : data + s.path;
      const cv::Mat a =
          rivage::flow::ResizeArea(rivage::ReadImage(path, rivage::ImageMode::kColor), 320, 240);
      const rivage::testing::WarpedPair pair = rivage::testing::WarpPair(
          a, rivage::testing::ViewChange(160, 120, s.degrees, s.scale, s.px, s.py, s.tx), s.gain,
          s.gamma, s.offset);
      const std::string prefix = out + "/" + s.name;
      rivage::WriteImage(prefix + "_a.png", pair.a);
      rivage::WriteImage(prefix + "_b.png", pair.b);
      rivage::flow::WriteFlo(prefix + "_truth.flo", pair.truth);
      std::printf("%s %s_a.png %s_b.png %s_truth.flo\n", s.name, prefix.c_str(), prefix.c_str(),
                  prefix.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hard_pairs: %s\n", e.what());
    return 3;
  }
  return 0;
}
