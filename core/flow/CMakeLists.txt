find_package(OpenMP REQUIRED)

rivage_add_library(rivage_flow
  SOURCES
    bicubic.cc
    big_block_arena.cc
    bp_kernels.cc
    bp_kernels_portable.cc
    dense_sift.cc
    dual_layer_bp.cc
    flicker_gif.cc
    flo_io.cc
    flow_lookup.cc
    flow_eval.cc
    flow_tools.cc
    local_search.cc
    page_size_choice.cc
    parallel.cc
    scene_match.cc
    shore_mask.cc
    sift_flow.cc
  PUBLIC_LINK rivage_geometry rivage_util opencv_core opencv_imgproc
  PRIVATE_LINK OpenMP::OpenMP_CXX GIF::GIF)
# The x86 kernels only on x86-64 (the portable ones everywhere, bp_kernels.h); AVX2 and
# AVX-512 run only where the CPU has them. No fused multiply-adds (-ffp-contract=off; AVX-512
# has them built in): they would change the bits. RIVAGE_PORTABLE_KERNELS builds as for
# another processor (to check that path on x86-64).
if(RIVAGE_X86_64 AND NOT RIVAGE_PORTABLE_KERNELS)
  target_sources(rivage_flow PRIVATE bp_kernels_sse2.cc bp_kernels_avx2.cc bp_kernels_avx512.cc)
  target_compile_definitions(rivage_flow PRIVATE RIVAGE_FLOW_X86_KERNELS)
  set_source_files_properties(bp_kernels_avx2.cc PROPERTIES COMPILE_OPTIONS
    "-mavx2;-ffp-contract=off")
  set_source_files_properties(bp_kernels_avx512.cc PROPERTIES COMPILE_OPTIONS
    "-mavx512f;-mavx512bw;-mavx512dq;-mavx512vl;-ffp-contract=off")
endif()
set_source_files_properties(bp_kernels_portable.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# Their x86-64-v4 clones (core/util/simd.h) have fused multiply-adds, which would change bits.
set_source_files_properties(bicubic.cc dense_sift.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
