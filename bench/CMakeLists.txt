# Benchmarks (Google Benchmark). Run: build/bench/<name>; figures go to docs/benchmarks.md.
rivage_add_benchmark(import_bench
  SOURCES import_bench.cc
  LINK rivage_survey)
rivage_add_benchmark(sim_bench SOURCES sim_bench.cc LINK rivage_sim)
rivage_add_benchmark(slam_bench SOURCES slam_bench.cc LINK rivage_slam opencv_core opencv_imgproc)

rivage_add_benchmark(flow_bench
  SOURCES flow_bench.cc
  LINK rivage_flow opencv_imgcodecs opencv_video opencv_optflow)
target_compile_definitions(flow_bench PRIVATE RIVAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
