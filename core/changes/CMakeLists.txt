find_package(PROJ CONFIG REQUIRED)

rivage_add_library(rivage_changes
  SOURCES
    annotation.cc
    change_candidates.cc
    geo.cc
    reproject.cc
  PUBLIC_LINK rivage_survey rivage_geometry rivage_util opencv_core
  PRIVATE_LINK rivage_flow opencv_imgproc)

# PROJ behind geo_transform.h, opened on first use: linked into rivage_changes, its ~35 shared
# libraries (curl, GnuTLS, Kerberos, ...) would load at every start of rivage-cli.
add_library(rivage_geo MODULE geo_plugin.cc)
target_include_directories(rivage_geo PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(rivage_geo PRIVATE ${RIVAGE_WARNINGS})
target_link_libraries(rivage_geo PRIVATE PROJ::proj)
set_target_properties(rivage_geo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
                      PREFIX "lib")
add_dependencies(rivage_changes rivage_geo)
