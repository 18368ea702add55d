# Comparison of two surveys (paper §6): registration of the view set's pairs, quality guess.
rivage_add_library(rivage_compare
  SOURCES
    compare_surveys.cc
    pair_files.cc
    pair_registration.cc
    quality.cc
  PUBLIC_LINK rivage_align rivage_cover rivage_engine rivage_flow rivage_project rivage_survey rivage_slam_map rivage_util
  PRIVATE_LINK rivage_image_io)
