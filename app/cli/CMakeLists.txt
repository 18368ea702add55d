rivage_add_library(rivage_cli_lib
  SOURCES
    arg_parser.cc
    progress_bar.cc
  PUBLIC_LINK rivage_util)

rivage_add_executable(rivage-cli
  SOURCES
    main.cc
    info_command.cc
    register_command.cc
    simulate_command.cc
    slam_command.cc
    truth_flow_command.cc
  LINK rivage_cli_lib rivage_survey rivage_sim rivage_slam
    rivage_flow rivage_image_io opencv_video ${CMAKE_DL_LIBS})
