rivage_add_library(rivage_survey
  SOURCES
    generic_importer.cc
    survey.cc
    survey_loader.cc
    survey_set.cc
    symphony_importer.cc
    utm.cc
  PUBLIC_LINK rivage_geometry rivage_util)
