rivage_add_library(rivage_util
  SOURCES
    atomic_output.cc
    diagnostics.cc
    feedback.cc
    file.cc
    json_writer.cc
    plugin.cc
    text.cc
    text_file.cc
  PUBLIC_LINK Threads::Threads
  PRIVATE_LINK ${CMAKE_DL_LIBS})

# JPEG/PNG input and output without OpenCV's imgcodecs (see image_io.h).
rivage_add_library(rivage_image_io
  SOURCES image_io.cc
  PUBLIC_LINK opencv_core
  PRIVATE_LINK opencv_imgproc JPEG::JPEG PNG::PNG)
