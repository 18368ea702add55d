rivage_add_library(rivage_cli_lib
  SOURCES
    arg_parser.cc
    child_program.cc
    engine_progress.cc
    interrupt.cc
    progress_bar.cc
  PUBLIC_LINK rivage_engine rivage_util)

# What `align` and `align-eval` share: options, the SLAM child process, the outputs.
rivage_add_library(rivage_cli_align
  SOURCES
    align_common.cc
  PUBLIC_LINK rivage_cli_lib rivage_align
  PRIVATE_LINK rivage_slam_map rivage_image_io)

# rivage-cli links no Ceres and no OpenCV video module: `slam` runs rivage-cli-slam (main.cc),
# and register --bench reaches OpenCV's flows through a plugin, so every start stays light.
rivage_add_executable(rivage-cli
  SOURCES
    main.cc
    align_command.cc
    compare_command.cc
    info_command.cc
    project_command.cc
    register_command.cc
    simulate_command.cc
    truth_flow_command.cc
    viewset_command.cc
    label_command.cc
    annotate_command.cc
    changes_command.cc
    export_command.cc
  LINK rivage_cli_lib rivage_cli_align rivage_project_export rivage_survey rivage_sim rivage_flow
       rivage_cover rivage_project rivage_compare rivage_engine
       rivage_image_io)

# OpenCV's DIS, Farneback and DeepFlow for register --bench (opencv_flows.h), opened on use.
add_library(rivage_opencv_flows MODULE opencv_flows_plugin.cc)
target_include_directories(rivage_opencv_flows PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(rivage_opencv_flows PRIVATE ${RIVAGE_WARNINGS})
target_link_libraries(rivage_opencv_flows PRIVATE opencv_video opencv_optflow opencv_core)
set_target_properties(rivage_opencv_flows PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/bin PREFIX "lib")
add_dependencies(rivage-cli rivage_opencv_flows)

rivage_add_executable(rivage-cli-slam
  SOURCES
    slam_main.cc
    slam_command.cc
  LINK rivage_cli_lib rivage_survey rivage_sim rivage_slam rivage_image_io)
add_dependencies(rivage-cli rivage-cli-slam)

# align-eval's Fig. 9-12 plots need Qt and QCustomPlot: a program of its own, which
# `rivage-cli align-eval` runs in its place (main.cc), so rivage-cli starts without Qt.
if(RIVAGE_BUILD_GUI)
  rivage_add_executable(rivage-cli-align-eval
    SOURCES
      align_eval_main.cc
      align_eval_command.cc
      align_plots.cc
    LINK rivage_cli_align rivage_align_eval rivage_sim rivage_survey Qt6::Widgets Qt6::PrintSupport
         Qt6::Svg QCustomPlotQt6::QCustomPlotQt6)
  add_dependencies(rivage-cli rivage-cli-align-eval)
endif()
set_source_files_properties(main.cc PROPERTIES COMPILE_DEFINITIONS RIVAGE_VERSION="${PROJECT_VERSION}")
