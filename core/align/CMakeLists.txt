rivage_add_library(rivage_align
  SOURCES
    align_options.cc
    align_surveys.cc
    alignment.cc
    appearance_align.cc
    cost_matrix.cc
    feature_cache.cc
    frame_sampling.cc
    matrix_image.cc
    pose_align.cc
    scene_scorers.cc
    sequence_path.cc
  PUBLIC_LINK rivage_survey rivage_util opencv_core
  PRIVATE_LINK rivage_geometry rivage_slam_map rivage_flow rivage_image_io opencv_imgproc
               opencv_features2d opencv_dnn)

# Scoring alignments against a reference (labels, simulator truth, another alignment).
rivage_add_library(rivage_align_eval
  SOURCES
    align_eval.cc
  PUBLIC_LINK rivage_align
  PRIVATE_LINK rivage_sim)
