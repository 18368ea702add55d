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

# The exact pixels `register --size` registers, for the side-by-side script
# (siftflow_vs_original.sh) to give the original release.
rivage_add_executable(resize_image SOURCES resize_image.cc LINK rivage_flow rivage_image_io)
set_target_properties(resize_image PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# What fresh memory costs (huge or 4 kB pages), behind the engine's arena (docs/benchmarks.md).
rivage_add_executable(page_cost SOURCES page_cost.cc)
set_target_properties(page_cost PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# The hard pairs of the SIFT Flow accuracy table (flow_hard_table.sh), as files.
rivage_add_executable(hard_pairs SOURCES hard_pairs.cc LINK rivage_flow rivage_image_io)
target_include_directories(hard_pairs PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(hard_pairs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# Not a Google Benchmark: the data behind compare's quality thresholds (docs/compare.md).
rivage_add_executable(compare_calibration
  SOURCES compare_calibration.cc
  LINK rivage_compare rivage_sim)
set_target_properties(compare_calibration PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

# Recall and precision of the suggested change candidates on the simulator (docs/changes.md).
rivage_add_executable(change_eval
  SOURCES change_eval.cc
  LINK rivage_changes rivage_flow rivage_sim rivage_survey rivage_project_export)
set_target_properties(change_eval PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)

rivage_add_benchmark(viewset_bench SOURCES viewset_bench.cc LINK rivage_cover)

# Next-pair latency and peak memory of the workstation on a stored comparison (printed table,
# not Google Benchmark: it needs a window under Xvfb). docs/benchmarks.md has the figures.
if(RIVAGE_BUILD_GUI)
  rivage_add_executable(workstation_bench SOURCES workstation_bench.cc LINK rivage_gui)
  set_target_properties(workstation_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  # The stored comparisons of a simulated project against the truth (docs/compare.md).
  # --plot draws with the workstation's quality plot (Qt, offscreen).
  rivage_add_executable(compare_truth
    SOURCES compare_truth.cc
    LINK rivage_compare rivage_project rivage_sim rivage_widgets Qt6::Widgets)
  set_target_properties(compare_truth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
