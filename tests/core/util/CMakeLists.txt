rivage_add_test(util_test
  SOURCES
    atomic_output_test.cc
    feedback_test.cc
    json_writer_test.cc
    text_test.cc
    text_file_test.cc
  LINK rivage_util)

# Compares against OpenCV's own codecs, so this test (only) links imgcodecs.
rivage_add_test(image_io_test
  SOURCES image_io_test.cc
  LINK rivage_image_io opencv_imgcodecs)
