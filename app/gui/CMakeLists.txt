set(CMAKE_AUTOMOC ON)

rivage_add_executable(rivage
  SOURCES
    main.cc
    main_window.cc
    main_window.h
  LINK rivage_widgets Qt6::Widgets)

# Embeds the compiled .qm under :/i18n/. scripts/update-translations.sh refreshes the .ts
# from app/ and widgets/ sources.
qt_add_translations(rivage
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/rivage_fr.ts
  RESOURCE_PREFIX /i18n)
