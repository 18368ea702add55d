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
