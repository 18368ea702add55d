find_package(OpenMP REQUIRED)

rivage_add_library(rivage_flow
  SOURCES
    bicubic.cc
    bp_kernels_avx2.cc
    bp_kernels_avx512.cc
    bp_kernels_sse2.cc
    dense_sift.cc
    dual_layer_bp.cc
    flicker_gif.cc
    flo_io.cc
    flow_lookup.cc
    flow_eval.cc
    flow_tools.cc
    local_search.cc
    scene_match.cc
    shore_mask.cc
    sift_flow.cc
  PUBLIC_LINK rivage_geometry rivage_util opencv_core opencv_imgproc
  PRIVATE_LINK OpenMP::OpenMP_CXX)
# The AVX2 and AVX-512 kernels run only where the CPU has them (bp_kernels.h). No fused
# multiply-adds (-ffp-contract=off; AVX-512 has them built in): they would change the bits.
set_source_files_properties(bp_kernels_avx2.cc PROPERTIES COMPILE_OPTIONS
  "-mavx2;-ffp-contract=off")
set_source_files_properties(bp_kernels_avx512.cc PROPERTIES COMPILE_OPTIONS
  "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-ffp-contract=off")
