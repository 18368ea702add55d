rivage_add_test(compare_test
  SOURCES
    compare_test.cc
  LINK rivage_compare rivage_image_io
  LABELS compare)
