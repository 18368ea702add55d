rivage_add_library(rivage_slam
  SOURCES
    feature_tracker.cc
    frame_selection.cc
    shore_map.cc
    slam_io.cc
    slam_options.cc
    slam_solver.cc
    slam_types.cc
    survey_slam.cc
    synthetic_survey.cc
    triangulation.cc
    truth_metrics.cc
  PUBLIC_LINK rivage_survey rivage_geometry rivage_util
  PRIVATE_LINK Ceres::ceres opencv_core opencv_imgproc opencv_video rivage_image_io)

# Reading SLAM results back (for the workstation and later steps) without Ceres or OpenCV.
rivage_add_library(rivage_slam_map
  SOURCES
    slam_result_reader.cc
  PUBLIC_LINK rivage_survey rivage_util)
