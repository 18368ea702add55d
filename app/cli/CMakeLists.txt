rivage_add_library(rivage_cli_lib
  SOURCES
    arg_parser.cc
    interrupt.cc
    progress_bar.cc
  PUBLIC_LINK rivage_util)

# rivage-cli links no Ceres and no OpenCV video module: `slam` runs rivage-cli-slam (main.cc),
# and register --bench opens OpenCV's flows with dlopen, so every start stays light.
rivage_add_executable(rivage-cli
  SOURCES
    main.cc
    info_command.cc
    project_command.cc
    register_command.cc
    simulate_command.cc
    truth_flow_command.cc
    viewset_command.cc
  LINK rivage_cli_lib rivage_survey rivage_sim rivage_flow rivage_cover rivage_project
       rivage_image_io ${CMAKE_DL_LIBS})

rivage_add_executable(rivage-cli-slam
  SOURCES
    slam_main.cc
    slam_command.cc
  LINK rivage_cli_lib rivage_survey rivage_sim rivage_slam rivage_image_io)
add_dependencies(rivage-cli rivage-cli-slam)
