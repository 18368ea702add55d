rivage_add_test(util_test
  SOURCES
    feedback_test.cc
    json_writer_test.cc
    text_test.cc
  LINK rivage_util)
