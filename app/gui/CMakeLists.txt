set(CMAKE_AUTOMOC ON)

# The window and its translations as a library, so GUI tests drive the real window.
rivage_add_library(rivage_gui
  SOURCES
    main_window.cc
    main_window.h
    translations.cc
    translations.h
  PUBLIC_LINK rivage_widgets Qt6::Widgets)

# Embeds the compiled .qm under :/i18n/. scripts/update-translations.sh refreshes the .ts
# from app/ and widgets/ sources.
qt_add_translations(rivage_gui
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/rivage_fr.ts ${PROJECT_SOURCE_DIR}/translations/rivage_en.ts
  RESOURCE_PREFIX /i18n
  OUTPUT_TARGETS rivage_gui_translation_targets)

rivage_add_executable(rivage
  SOURCES main.cc
  LINK rivage_gui)
