find_package(PROJ CONFIG REQUIRED)

rivage_add_library(rivage_changes
  SOURCES
    annotation.cc
    change_candidates.cc
    geo.cc
  PUBLIC_LINK rivage_survey rivage_geometry rivage_util opencv_core
  PRIVATE_LINK opencv_imgproc PROJ::proj)
