rivage_add_test(widgets_test
  SOURCES
    trajectory_map_view_test.cc
    slam_plot_test.cc
    task_manager_test.cc
    time_cursor_test.cc
    viewers_test.cc
    panels_test.cc
  LINK rivage_widgets Qt6::Widgets QCustomPlotQt6::QCustomPlotQt6
  XVFB)

find_package(Qt6 6.4 REQUIRED COMPONENTS Test)  # QtTest drives the labelling keys
rivage_add_test(labeling_test
  SOURCES labeling_test.cc
  LINK rivage_label_widgets rivage_widgets Qt6::Widgets Qt6::Test
  XVFB)
