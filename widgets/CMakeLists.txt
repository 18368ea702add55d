# Qt widgets of the workstation: views only, no algorithms (those live in core/).
set(CMAKE_AUTOMOC ON)

rivage_add_library(rivage_widgets
  SOURCES
    common/survey_model.cc
    common/survey_model.h
    common/survey_palette.cc
    common/time_cursor.cc
    common/time_cursor.h
    map/trajectory_map_view.cc
    map/trajectory_map_view.h
    plots/cost_matrix_view.cc
    plots/cost_matrix_view.h
    plots/lazy_replot.cc
    plots/lazy_replot.h
    plots/plot_export.cc
    plots/plot_export.h
    plots/quality_plot.cc
    plots/quality_plot.h
    plots/slam_plot.cc
    plots/slam_plot.h
    plots/survey_plot.cc
    plots/survey_plot.h
    tasks/jobs_panel.cc
    tasks/jobs_panel.h
    tasks/task_manager.cc
    tasks/task_manager.h
    tasks/task_progress_widget.cc
    tasks/task_progress_widget.h
    timeline/project_timeline.cc
    timeline/project_timeline.h
    timeline/survey_timeline.cc
    timeline/survey_timeline.h
    viewers/flicker_panel.cc
    viewers/flicker_panel.h
    viewers/flicker_view.cc
    viewers/flicker_view.h
    viewers/frame_view.cc
    viewers/frame_view.h
    viewers/image_cache.cc
    viewers/image_cache.h
    viewers/image_canvas.cc
    viewers/image_canvas.h
    viewers/side_by_side_view.cc
    viewers/side_by_side_view.h
    viewers/view_link.cc
    viewers/view_link.h
    vtk/vtk_opengl_widget.cc
    vtk/vtk_opengl_widget.h
  PUBLIC_LINK rivage_survey rivage_slam_map rivage_flow rivage_engine Qt6::Widgets
              Qt6::OpenGLWidgets Qt6::Concurrent
  PRIVATE_LINK QCustomPlotQt6::QCustomPlotQt6 Qt6::Svg ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS rivage_widgets MODULES ${VTK_LIBRARIES})

# The labelling tools (issue 12): a library of their own so that the workstation's and the
# labels' widgets are listed apart.
rivage_add_library(rivage_label_widgets
  SOURCES
    labels/changes_panel.cc
    labels/changes_panel.h
    labels/coarse_truth_panel.cc
    labels/coarse_truth_panel.h
    labels/correspondence_panel.cc
    labels/correspondence_panel.h
    labels/labeling_panel.cc
    labels/labeling_panel.h
    labels/labeling_session.cc
    labels/labeling_session.h
    labels/shape_tool.cc
    labels/shape_tool.h
    labels/study_plot.cc
    labels/study_plot.h
  PUBLIC_LINK rivage_labels rivage_widgets Qt6::Widgets
  PRIVATE_LINK QCustomPlotQt6::QCustomPlotQt6)
