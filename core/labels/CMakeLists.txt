rivage_add_library(rivage_labels
  SOURCES
    label.cc
    label_io.cc
    label_journal.cc
  PUBLIC_LINK rivage_util)
