rivage_add_test(geometry_test
  SOURCES
    camera_model_test.cc
    landmark_class_test.cc
    rigid3_test.cc
    symphony_pose_test.cc
  LINK rivage_geometry opencv_calib3d)
