cmake_minimum_required(VERSION 3.22)
# C is enabled because VTK's config looks for MPI::MPI_C.
project(Rivage VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(RIVAGE_BUILD_TESTS "Build the test suite" ON)
option(RIVAGE_BUILD_BENCH "Build the benchmarks" ON)
option(RIVAGE_BUILD_GUI "Build the workstation (Qt6 + VTK)" ON)
option(RIVAGE_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
# x86 SIMD builds (-mavx2, -mavx512*, target_clones) only on x86-64; portable code elsewhere.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|x64)$")
  set(RIVAGE_X86_64 TRUE)
else()
  set(RIVAGE_X86_64 FALSE)
endif()
option(RIVAGE_PORTABLE_KERNELS "Build the portable SIMD kernels only, as off x86-64" OFF)
option(RIVAGE_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
# A comma-separated list passed to -fsanitize=, e.g. address,undefined (scripts/ci-extra.sh).
set(RIVAGE_SANITIZE "" CACHE STRING "Sanitizers to build everything with (e.g. address,undefined)")
if(RIVAGE_SANITIZE)
  # Every UBSan finding stops the program, so a test cannot pass over one.
  # Line tables are enough for symbolised reports and compile much faster than full -g.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(rivage_sanitize_debug -gline-tables-only)
  else()
    set(rivage_sanitize_debug -g1)
  endif()
  add_compile_options(-fsanitize=${RIVAGE_SANITIZE} -fno-omit-frame-pointer
                      ${rivage_sanitize_debug})
  add_link_options(-fsanitize=${RIVAGE_SANITIZE})
  if(RIVAGE_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()
if(RIVAGE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RIVAGE_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  # Coverage for libFuzzer in every library the targets reach; the targets add the driver.
  # With RIVAGE_SANITIZE this one build serves both the sanitizer suite and the fuzzers
  # (scripts/ci-extra.sh): the other executables link the sanitizer runtime, which defines
  # the coverage callbacks.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(RivageHelpers)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d video dnn
             optflow ximgproc)
find_package(Ceres 2 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(JPEG REQUIRED)
find_package(PNG REQUIRED)
find_package(GIF 5 REQUIRED)  # the flicker GIFs (core/flow/flicker_gif)
if(RIVAGE_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent
               Sql PrintSupport Svg LinguistTools)
  find_package(QCustomPlotQt6 REQUIRED)  # after Qt6; the package "QCustomPlot" is Qt5
  # Listing components keeps VTK from pulling its Qt5 GUI module.
  find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor
               CommonTransforms FiltersCore FiltersSources FiltersGeneral RenderingCore
               RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle)
endif()
if(RIVAGE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(RIVAGE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(core)
if(RIVAGE_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(RIVAGE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RIVAGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
