rivage_add_library(rivage_sim
  SOURCES
    truth_io.cc
  PUBLIC_LINK rivage_survey rivage_geometry rivage_util)
