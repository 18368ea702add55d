rivage_add_library(rivage_survey
  SOURCES
    frame_image.cc
    generic_importer.cc
    import_checks.cc
    import_report.cc
    survey.cc
    survey_loader.cc
    survey_set.cc
    symphony_importer.cc
    utm.cc
  PUBLIC_LINK rivage_geometry rivage_util
  PRIVATE_LINK opencv_core rivage_image_io)
