#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace rivage::flow {

// Writes an endlessly looping animated GIF (256 gray levels) of the frames, e.g. image 1 and
// image 2 warped onto it: flicking between them shows what the registration aligned. Frames
// are 8-bit gray or BGR, all the same size. delay in 1/100 s per frame. (OpenCV 4.6 has no
// GIF writer, hence this small LZW encoder.)
void WriteFlickerGif(const std::string& path, const std::vector<cv::Mat>& frames,
                     int delay_cs = 50);

// The GIF image-data LZW encoding of 8-bit indices (minimum code size 8), without the
// sub-block framing. Exposed for tests.
std::vector<uint8_t> GifLzwEncode(const uint8_t* indices, size_t count);

}  // namespace rivage::flow
