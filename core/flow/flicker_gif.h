#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace rivage::flow {

// Writes an endlessly looping animated GIF of the frames, e.g. image 1 and image 2 warped onto
// it: flicking between them shows what the registration aligned. Frames are 8-bit gray or
// BGR, all the same size; delay in 1/100 s per frame. One palette for every frame (so a colour
// that does not change keeps its index and does not flicker): the 256 grey levels when every
// frame is gray, else giflib's median cut of all frames' colours. Encoded by giflib (OpenCV
// 4.6 has no GIF writer). Throws rivage::Error naming `path`.
void WriteFlickerGif(const std::string& path, const std::vector<cv::Mat>& frames,
                     int delay_cs = 50);

}  // namespace rivage::flow
