rivage_add_test(cli_test
  SOURCES
    cli_info_test.cc
    cli_project_test.cc
    engine_progress_test.cc
    interrupt_test.cc
    cli_hardening_test.cc
    arg_parser_test.cc
  LINK rivage_cli_lib rivage_engine rivage_util)
add_dependencies(cli_test rivage-cli)
if(RIVAGE_BUILD_GUI)
  add_dependencies(cli_test rivage)  # rivage --help without a display
endif()

rivage_add_test(cli_startup_test
  SOURCES cli_startup_test.cc)
add_dependencies(cli_startup_test rivage-cli)

rivage_add_test(cli_align_test
  SOURCES cli_align_test.cc
  LINK rivage_align rivage_sim
  LABELS sim)
add_dependencies(cli_align_test rivage-cli)

if(RIVAGE_BUILD_GUI)
  rivage_add_test(gui_app_test
    SOURCES gui_app_test.cc
    LINK Qt6::Gui
    XVFB)
  add_dependencies(gui_app_test rivage)
endif()

if(RIVAGE_BUILD_GUI)
  rivage_add_test(main_window_test
    SOURCES main_window_test.cc
    LINK rivage_gui
    XVFB)
  rivage_add_test(label_undo_test
    SOURCES label_undo_test.cc
    LINK rivage_gui)
  # The real window as a child process that labels until labels_kill_test SIGKILLs it.
  add_executable(labels_kill_child labels_kill_child.cc)
  target_include_directories(labels_kill_child PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(labels_kill_child PRIVATE ${RIVAGE_WARNINGS})
  target_link_libraries(labels_kill_child PRIVATE rivage_gui)
  set_target_properties(labels_kill_child PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                     ${PROJECT_BINARY_DIR}/tests)
  rivage_add_test(labels_kill_test
    SOURCES labels_kill_test.cc
    LINK rivage_label_store rivage_image_io
    XVFB)
  add_dependencies(labels_kill_test labels_kill_child)
  rivage_add_test(labels_window_test
    SOURCES labels_window_test.cc
    LINK rivage_gui
    XVFB)
  rivage_add_test(workstation_test
    SOURCES workstation_test.cc
    LINK rivage_gui rivage_flow QCustomPlotQt6::QCustomPlotQt6
    XVFB)
endif()

rivage_add_test(cli_viewset_test
  SOURCES cli_viewset_test.cc
  LINK rivage_util)
add_dependencies(cli_viewset_test rivage-cli)

rivage_add_test(cli_labels_test
  SOURCES cli_labels_test.cc
  LINK rivage_label_store)
add_dependencies(cli_labels_test rivage-cli)

rivage_add_test(cli_compare_test
  SOURCES cli_compare_test.cc
  LINK rivage_util)
add_dependencies(cli_compare_test rivage-cli)

rivage_add_test(cli_end_to_end_test
  SOURCES cli_end_to_end_test.cc
  LINK rivage_sim rivage_slam_map rivage_flow rivage_survey
  LABELS sim)
add_dependencies(cli_end_to_end_test rivage-cli)
