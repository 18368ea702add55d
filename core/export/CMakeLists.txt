rivage_add_library(rivage_export
  SOURCES
    export_writers.cc
  PUBLIC_LINK rivage_changes rivage_labels rivage_util opencv_core
  PRIVATE_LINK opencv_imgproc)

# The export and the candidates of a whole project (project file, pair files, surveys).
rivage_add_library(rivage_project_export
  SOURCES project_export.cc
  PUBLIC_LINK rivage_export rivage_label_store rivage_compare rivage_project rivage_survey
              rivage_slam_map rivage_flow rivage_image_io)
