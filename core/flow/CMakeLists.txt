find_package(OpenMP REQUIRED)

rivage_add_library(rivage_flow
  SOURCES
    dense_sift.cc
    dual_layer_bp.cc
    flicker_gif.cc
    flo_io.cc
    flow_eval.cc
    flow_tools.cc
    local_search.cc
    scene_match.cc
    shore_mask.cc
    sift_flow.cc
  PUBLIC_LINK rivage_geometry rivage_util opencv_core opencv_imgproc
  PRIVATE_LINK OpenMP::OpenMP_CXX)
