# The project file (SQLite) and what is stored in it; Qt-free.
rivage_add_library(rivage_project
  SOURCES
    project.cc
    schema.cc
    sqlite.cc
    survey_import.cc
  PUBLIC_LINK rivage_align rivage_survey rivage_util
  PRIVATE_LINK SQLite::SQLite3)
