rivage_add_test(survey_test
  SOURCES
    generic_importer_test.cc
    survey_set_test.cc
    symphony_importer_test.cc
    utm_test.cc
  LINK rivage_survey rivage_image_io opencv_core)
