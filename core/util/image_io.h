#pragma once

#include <cstddef>
#include <string>

#include <opencv2/core/mat.hpp>

namespace rivage {

// JPEG and PNG reading and writing through libjpeg(-turbo) and libpng directly, so that
// programs need not link OpenCV's imgcodecs: Debian's build of it links GDAL and ~140 shared
// libraries, which cost ~0.13 s of start-up per process (docs/benchmarks.md).
enum class ImageMode {
  kColor,  // 8-bit BGR (gray files are expanded)
  kGray,   // 8-bit single channel (colour JPEGs by libjpeg as imread does; colour PNGs by
           // cvtColor BGR2GRAY, within one grey level of imread)
};

// Reads a JPEG or PNG file (recognised by its signature, not its name). PNGs are read
// through libpng's simplified API (alpha flattened onto black, 16-bit samples treated as
// linear light, as that API does). EXIF orientation is not applied. Throws rivage::Error
// with the path when the file is missing, of another format or corrupt.
cv::Mat ReadImage(const std::string& path, ImageMode mode = ImageMode::kColor);
// What ReadImage does once it has read the file: decodes the bytes of a JPEG or PNG file;
// `name` stands for them in messages.
cv::Mat DecodeImage(const unsigned char* data, size_t size, const std::string& name,
                    ImageMode mode = ImageMode::kColor);

// The width and height from a JPEG or PNG header, without decoding the pixels. Throws
// rivage::Error with the path when the header cannot be read.
cv::Size ReadImageSize(const std::string& path);

// Writes an 8-bit 1-, 3- (BGR) or 4-channel (BGRA) image; the format follows the extension:
// .jpg/.jpeg (baseline, 4:2:0, `jpeg_quality` 0–100, not optimised: byte-for-byte
// deterministic) or .png. Throws rivage::Error on failure.
void WriteImage(const std::string& path, const cv::Mat& image, int jpeg_quality = 95);

}  // namespace rivage
