rivage_add_library(rivage_export
  SOURCES
    export_writers.cc
  PUBLIC_LINK rivage_changes rivage_labels rivage_util opencv_core
  PRIVATE_LINK opencv_imgproc)
