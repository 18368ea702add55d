rivage_add_library(rivage_geometry
  SOURCES
    camera_model.cc
    landmark_class.cc
    rigid3.cc
    symphony_pose.cc
  PUBLIC_LINK Eigen3::Eigen)
