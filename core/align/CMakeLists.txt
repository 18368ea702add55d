rivage_add_library(rivage_align
  SOURCES
    alignment.cc
  PUBLIC_LINK rivage_survey rivage_util)
