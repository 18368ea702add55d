rivage_add_library(rivage_labels
  SOURCES
    coarse_truth.cc
    label.cc
    label_io.cc
    label_journal.cc
  PUBLIC_LINK rivage_changes rivage_survey rivage_util)

# The labels' tables in the project file (schema module "labels").
rivage_add_library(rivage_label_store
  SOURCES label_store.cc
  PUBLIC_LINK rivage_labels rivage_changes rivage_project)
