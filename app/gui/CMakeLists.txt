set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

# The window and its translations as a library, so GUI tests drive the real window.
rivage_add_library(rivage_gui
  SOURCES
    compare_job.cc
    compare_job.h
    comparison_controller.cc
    comparison_controller.h
    cost_matrix_folder.cc
    cost_matrix_folder.h
    label_controller.cc
    label_controller.h
    label_undo.cc
    label_undo.h
    main_window.cc
    main_window.h
    main_window_compare.cc
    main_window_menus.cc
    main_window_open.cc
    shortcuts.cc
    shortcuts.h
    translations.cc
    translations.h
    ${PROJECT_SOURCE_DIR}/resources/icons.qrc
  PUBLIC_LINK rivage_widgets rivage_label_widgets rivage_project_export rivage_project
              rivage_engine rivage_align rivage_compare Qt6::Widgets)

# Embeds the compiled .qm under :/i18n/. scripts/update-translations.sh refreshes the .ts
# from app/ and widgets/ sources.
qt_add_translations(rivage_gui
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/rivage_fr.ts ${PROJECT_SOURCE_DIR}/translations/rivage_en.ts
  RESOURCE_PREFIX /i18n
  OUTPUT_TARGETS rivage_gui_translation_targets)

rivage_add_executable(rivage
  SOURCES main.cc
  LINK rivage_gui)
target_compile_definitions(rivage PRIVATE RIVAGE_VERSION="${PROJECT_VERSION}")
