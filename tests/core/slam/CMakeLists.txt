rivage_add_test(rivage_slam_test
  SOURCES
    cost_functions_test.cc
    feature_tracker_test.cc
    frame_selection_test.cc
    slam_io_test.cc
    survey_slam_test.cc
    triangulation_test.cc
  LINK rivage_slam Ceres::ceres opencv_core opencv_imgproc)

rivage_add_test(slam_result_reader_test
  SOURCES slam_result_reader_test.cc
  LINK rivage_slam_map)
