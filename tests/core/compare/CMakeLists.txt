rivage_add_test(compare_test
  SOURCES
    compare_surveys_test.cc
    compare_test.cc
  LINK rivage_compare rivage_engine rivage_project rivage_sim rivage_image_io
  LABELS compare)
