
rivage_add_benchmark(rivage_flow_bench
  SOURCES flow_bench.cc
  LINK rivage_flow opencv_imgcodecs opencv_video opencv_optflow)
target_compile_definitions(rivage_flow_bench PRIVATE RIVAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
