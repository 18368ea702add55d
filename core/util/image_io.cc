#include "core/util/image_io.h"

#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <memory>
#include <vector>

// clang-format off
#include <jpeglib.h>  // needs <cstdio> first
#include <jerror.h>
// clang-format on
#include <png.h>
#include <zlib.h>

#include <opencv2/imgproc.hpp>

#include "core/util/error.h"

namespace rivage {
namespace {

struct FileCloser {
  void operator()(FILE* f) const {
    if (f != nullptr) std::fclose(f);
  }
};
using File = std::unique_ptr<FILE, FileCloser>;

struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void JpegErrorExit(j_common_ptr cinfo) {
  auto* err = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, err->message);
  std::longjmp(err->jump, 1);
}

void JpegSilent(j_common_ptr, int) {}

// Decoding: libjpeg only warns when the image data ends early — at the end of the file, or at
// a marker that cuts the data short (a copy cut and closed by an end marker) — and fills the
// rest grey; such an image is refused (a truncated copy once went into registration and SLAM
// unnoticed), and at once: a 200-byte file claiming 57,536 × 2,818 pixels took seconds to fill.
// Other warnings (extraneous bytes before a marker, as some cameras write) are harmless.
void JpegWarnTruncation(j_common_ptr cinfo, int level) {
  if (level < 0 &&
      (cinfo->err->msg_code == JWRN_JPEG_EOF || cinfo->err->msg_code == JWRN_HIT_MARKER))
    JpegErrorExit(cinfo);
}

// Where a decoder reads from: an open file (headers only: the whole file is not needed) or
// bytes in memory (whole images, read at once by ReadImage).
struct Source {
  FILE* file = nullptr;
  const unsigned char* data = nullptr;
  size_t size = 0;
};

// More pixels than any camera gives: a corrupt or hostile header, refused before allocating.
constexpr double kMaxImagePixels = 1 << 28;
// The whole image is allocated before any data is decoded (and a progressive JPEG's decoder
// clears all its coefficients first), so a few bytes that claim many pixels would cost their
// full size at once. Photographs compress to a few pixels per byte; a flat colour, even with
// optimised Huffman tables, to under 300 (2 bits per 8 × 8 block): 1,024 leaves room.
constexpr double kMaxJpegPixelsPerByte = 1024;
// With `header_size`, only the header is read and its size returned there. No C++ object
// with a destructor may live across the setjmp below.
bool DecodeJpeg(const Source& source, ImageMode mode, cv::Mat* out, cv::Size* header_size,
                std::string* why) {
  jpeg_decompress_struct cinfo;
  JpegError err;
  cinfo.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = JpegErrorExit;
  err.mgr.emit_message = JpegWarnTruncation;
  if (setjmp(err.jump)) {
    *why = err.message;
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  if (source.file != nullptr)
    jpeg_stdio_src(&cinfo, source.file);
  else
    jpeg_mem_src(&cinfo, source.data, static_cast<unsigned long>(source.size));
  jpeg_read_header(&cinfo, TRUE);
  if (header_size != nullptr) {
    *header_size =
        cv::Size(static_cast<int>(cinfo.image_width), static_cast<int>(cinfo.image_height));
    jpeg_destroy_decompress(&cinfo);
    return true;
  }
  if (static_cast<double>(cinfo.image_width) * cinfo.image_height > kMaxImagePixels) {
    std::snprintf(err.message, sizeof(err.message), "%ux%u pixels is more than an image may have",
                  cinfo.image_width, cinfo.image_height);
    std::longjmp(err.jump, 1);
  }
  if (source.data != nullptr && static_cast<double>(cinfo.image_width) * cinfo.image_height >
                                    kMaxJpegPixelsPerByte * static_cast<double>(source.size)) {
    std::snprintf(err.message, sizeof(err.message),
                  "%ux%u pixels from %zu bytes: more than a photograph compresses to "
                  "(damaged header?)",
                  cinfo.image_width, cinfo.image_height, source.size);
    std::longjmp(err.jump, 1);
  }
  const bool gray = mode == ImageMode::kGray;
  cinfo.out_color_space = gray ? JCS_GRAYSCALE : JCS_EXT_BGR;
  jpeg_start_decompress(&cinfo);
  out->create(static_cast<int>(cinfo.output_height), static_cast<int>(cinfo.output_width),
              gray ? CV_8UC1 : CV_8UC3);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = out->ptr<uint8_t>(static_cast<int>(cinfo.output_scanline));
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

bool EncodeJpeg(FILE* file, const cv::Mat& image, int quality, std::string* why) {
  jpeg_compress_struct cinfo;
  JpegError err;
  cinfo.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = JpegErrorExit;
  err.mgr.emit_message = JpegSilent;
  if (setjmp(err.jump)) {
    *why = err.message;
    jpeg_destroy_compress(&cinfo);
    return false;
  }
  jpeg_create_compress(&cinfo);
  jpeg_stdio_dest(&cinfo, file);
  cinfo.image_width = static_cast<JDIMENSION>(image.cols);
  cinfo.image_height = static_cast<JDIMENSION>(image.rows);
  cinfo.input_components = image.channels();
  cinfo.in_color_space =
      image.channels() == 1 ? JCS_GRAYSCALE : (image.channels() == 3 ? JCS_EXT_BGR : JCS_EXT_BGRX);
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, quality, TRUE);
  cinfo.optimize_coding = FALSE;
  jpeg_start_compress(&cinfo, TRUE);
  while (cinfo.next_scanline < cinfo.image_height) {
    JSAMPROW row = const_cast<uint8_t*>(image.ptr<uint8_t>(static_cast<int>(cinfo.next_scanline)));
    jpeg_write_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  return true;
}

bool DecodePng(const Source& source, ImageMode mode, cv::Mat* out, std::string* why) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, source.data, source.size)) {
    *why = img.message;
    return false;
  }
  if (static_cast<double>(img.width) * img.height > kMaxImagePixels) {
    *why = std::to_string(img.width) + "x" + std::to_string(img.height) +
           " pixels is more than an image may have";
    png_image_free(&img);
    return false;
  }
  const bool colour_file = (img.format & PNG_FORMAT_FLAG_COLOR) != 0;
  // Read in the file's own colour model, then convert like OpenCV would.
  img.format = colour_file ? PNG_FORMAT_BGR : PNG_FORMAT_GRAY;
  cv::Mat native(static_cast<int>(img.height), static_cast<int>(img.width),
                 colour_file ? CV_8UC3 : CV_8UC1);
  if (!png_image_finish_read(&img, nullptr, native.data, static_cast<png_int_32>(native.step[0]),
                             nullptr)) {
    *why = img.message;
    png_image_free(&img);
    return false;
  }
  const bool want_gray = mode == ImageMode::kGray;
  if (colour_file && want_gray) {
    cv::cvtColor(native, *out, cv::COLOR_BGR2GRAY);
  } else if (!colour_file && !want_gray) {
    cv::cvtColor(native, *out, cv::COLOR_GRAY2BGR);
  } else {
    *out = native;
  }
  return true;
}

void PngErrorExit(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}

void PngSilent(png_structp, png_const_charp) {}

// zlib level 1 on the "up" filter with run-length matching: at 320x240 a registration's warped
// image takes 3.4 ms and 137 kB, where libpng's own fast settings (level 3, no filter) took
// 5.5 ms and 152 kB; grey cost maps 1.1 ms instead of 2.0 (docs/benchmarks.md).
bool EncodePng(const std::string& path, const cv::Mat& image, std::string* why) {
  File file(std::fopen(path.c_str(), "wb"));
  if (!file) {
    *why = "cannot create the file";
    return false;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, why, PngErrorExit, PngSilent);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    *why = "out of memory";
    return false;
  }
  // No object with a destructor is made between here and the last libpng call.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file.get());
  const int channels = image.channels();
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), 8,
               channels == 1   ? PNG_COLOR_TYPE_GRAY
               : channels == 3 ? PNG_COLOR_TYPE_RGB
                               : PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, Z_RLE);
  png_write_info(png, info);
  if (channels > 1) png_set_bgr(png);  // OpenCV's order
  for (int y = 0; y < image.rows; ++y) png_write_row(png, image.ptr<png_byte>(y));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file.release()) != 0) {
    *why = "write error";
    return false;
  }
  return true;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

cv::Mat ReadImage(const std::string& path, ImageMode mode) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw Error(path + ": cannot open the image");
  std::vector<unsigned char> bytes;
  unsigned char buffer[1 << 16];
  for (size_t n; (n = std::fread(buffer, 1, sizeof(buffer), file.get())) > 0;)
    bytes.insert(bytes.end(), buffer, buffer + n);
  if (std::ferror(file.get())) throw Error(path + ": cannot read the image (read error)");
  return DecodeImage(bytes.data(), bytes.size(), path, mode);
}

cv::Mat DecodeImage(const unsigned char* data, size_t size, const std::string& name,
                    ImageMode mode) {
  const Source source{nullptr, data, size};
  cv::Mat image;
  std::string why;
  bool ok = false;
  if (size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF) {
    ok = DecodeJpeg(source, mode, &image, nullptr, &why);
  } else if (size >= 8 && png_sig_cmp(data, 0, 8) == 0) {
    ok = DecodePng(source, mode, &image, &why);
  } else {
    why = "unknown format (JPEG and PNG are supported)";
  }
  if (!ok || image.empty()) {
    throw Error(name + ": cannot read image (" + (why.empty() ? "corrupt file" : why) + ")");
  }
  return image;
}

cv::Size ReadImageSize(const std::string& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw Error(path + ": cannot open the image");
  unsigned char sig[8] = {};
  const size_t got = std::fread(sig, 1, sizeof(sig), file.get());
  std::rewind(file.get());
  cv::Size size;
  std::string why = "unknown format (JPEG and PNG are supported)";
  bool ok = false;
  if (got >= 3 && sig[0] == 0xFF && sig[1] == 0xD8 && sig[2] == 0xFF) {
    ok = DecodeJpeg(Source{file.get()}, ImageMode::kGray, nullptr, &size, &why);
  } else if (got == 8 && png_sig_cmp(sig, 0, 8) == 0) {
    png_image img{};
    img.version = PNG_IMAGE_VERSION;
    ok = png_image_begin_read_from_file(&img, path.c_str()) != 0;
    why = img.message;
    size = cv::Size(static_cast<int>(img.width), static_cast<int>(img.height));
    png_image_free(&img);
  }
  if (!ok) throw Error(path + ": cannot read the image header (" + why + ")");
  return size;
}

void WriteImage(const std::string& path, const cv::Mat& image, int jpeg_quality) {
  RIVAGE_CHECK(!image.empty() && image.depth() == CV_8U &&
                   (image.channels() == 1 || image.channels() == 3 || image.channels() == 4),
               path + ": only 8-bit images with 1, 3 or 4 channels can be written");
  const cv::Mat contiguous = image.isContinuous() ? image : image.clone();
  const std::string ext = Lower(path.substr(
      path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.')));
  std::string why;
  bool ok = false;
  if (ext == ".jpg" || ext == ".jpeg") {
    File file(std::fopen(path.c_str(), "wb"));
    if (!file) throw Error(path + ": cannot write the image (cannot create the file)");
    ok = EncodeJpeg(file.get(), contiguous, jpeg_quality, &why);
    ok = (std::fflush(file.get()) == 0) && ok;
  } else if (ext == ".png") {
    ok = EncodePng(path, contiguous, &why);
  } else {
    why = "unknown extension (use .jpg, .jpeg or .png)";
  }
  if (!ok) throw Error(path + ": cannot write the image (" + why + ")");
}

}  // namespace rivage
