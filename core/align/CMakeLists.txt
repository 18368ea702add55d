rivage_add_library(rivage_align
  SOURCES
    align_options.cc
    align_surveys.cc
    alignment.cc
    appearance_align.cc
    cnn_network.cc
    cost_matrix.cc
    feature_cache.cc
    frame_sampling.cc
    matrix_image.cc
    pose_align.cc
    scene_scorers.cc
    sequence_path.cc
  PUBLIC_LINK rivage_survey rivage_util opencv_core
  PRIVATE_LINK rivage_geometry rivage_slam_map rivage_flow rivage_image_io opencv_imgproc
               opencv_features2d)

# The cnn method's network (OpenCV DNN, with protobuf) as a plugin that rivage_align loads on
# first use (cnn_network.h): linked into rivage-cli, DNN cost every start ~12 ms of CPU.
add_library(rivage_align_cnn MODULE cnn_network_plugin.cc)
target_include_directories(rivage_align_cnn PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(rivage_align_cnn PRIVATE ${RIVAGE_WARNINGS})
target_link_libraries(rivage_align_cnn PRIVATE opencv_dnn opencv_core)
set_target_properties(rivage_align_cnn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_dependencies(rivage_align rivage_align_cnn)

# Scoring alignments against a reference (labels, simulator truth, another alignment).
rivage_add_library(rivage_align_eval
  SOURCES
    align_eval.cc
  PUBLIC_LINK rivage_align
  PRIVATE_LINK rivage_sim)
