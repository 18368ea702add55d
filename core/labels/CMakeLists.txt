rivage_add_library(rivage_labels
  SOURCES
    label.cc
    label_io.cc
  PUBLIC_LINK rivage_util)
