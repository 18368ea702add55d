# One helper each for libraries, executables and tests, so every target gets the same
# warnings, include root and output folders.

set(RIVAGE_WARNINGS -Wall -Wextra)
if(RIVAGE_WERROR)
  list(APPEND RIVAGE_WARNINGS -Werror)
endif()

# rivage_add_library(NAME SOURCES ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
function(rivage_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${RIVAGE_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LINK} PRIVATE ${ARG_PRIVATE_LINK})
endfunction()

# rivage_add_executable(NAME SOURCES ... [LINK ...])
function(rivage_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${RIVAGE_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LINK})
endfunction()

# The trees' absolute paths live in one object, not in every test's flags, so test objects are
# shared by ccache across checkouts (tests/support/test_paths.h).
function(rivage_add_test_paths_library)
  add_library(rivage_test_paths STATIC ${PROJECT_SOURCE_DIR}/tests/support/test_paths.cc)
  target_include_directories(rivage_test_paths PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(rivage_test_paths PRIVATE ${RIVAGE_WARNINGS})
  target_compile_definitions(rivage_test_paths PRIVATE
    RIVAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" RIVAGE_BINARY_DIR="${PROJECT_BINARY_DIR}")
endfunction()

# rivage_add_test(NAME SOURCES ... [LINK ...] [LABELS ...] [XVFB])
# XVFB tests need an X server: they run under xvfb-run with a private XDG_RUNTIME_DIR.
function(rivage_add_test name)
  cmake_parse_arguments(ARG "XVFB" "" "SOURCES;LINK;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${RIVAGE_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} rivage_test_paths GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(ARG_XVFB)
    add_test(NAME ${name}
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/run-headless.sh $<TARGET_FILE:${name}>)
    # Serial: parallel xvfb-run -a can race for the same display number.
    set_tests_properties(${name} PROPERTIES LABELS "gui;${ARG_LABELS}" TIMEOUT 300 RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 600)
  endif()
endfunction()

# rivage_add_benchmark(NAME SOURCES ... [LINK ...])
function(rivage_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${RIVAGE_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} benchmark::benchmark)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()
