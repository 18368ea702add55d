# libFuzzer targets (docs/robustness.md). Without RIVAGE_FUZZ each target is built with a
# small replay driver and its corpus (corpus/<target>/: real and broken samples) runs as a
# test, so every build checks the corpus; with RIVAGE_FUZZ (clang) they are real fuzzers:
#   build-fuzz/fuzz/<target>_fuzzer tests/fuzz/corpus/<target> -max_total_time=60
set(fuzz_targets
  symphony_importer generic_importer flo_reader truth_reader slam_map_reader image_reader
  labels_reader project_opener)
set(symphony_importer_link rivage_survey)
set(generic_importer_link rivage_survey)
set(flo_reader_link rivage_flow)
set(truth_reader_link rivage_sim)
set(slam_map_reader_link rivage_slam_map)
set(image_reader_link rivage_image_io)
set(labels_reader_link rivage_labels)
set(project_opener_link rivage_project)

# `fuzzers`: every libFuzzer target and nothing else (CI's fuzz smoke builds just these).
if(RIVAGE_FUZZ)
  add_custom_target(fuzzers)
endif()
foreach(target IN LISTS fuzz_targets)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  if(RIVAGE_FUZZ)
    set(exe ${target}_fuzzer)
    rivage_add_executable(${exe} SOURCES ${target}_fuzzer.cc LINK ${${target}_link})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    add_dependencies(fuzzers ${exe})
    # -runs=0: libFuzzer runs every corpus file once and stops (no fuzzing in the suite).
    set(replay ${exe} -runs=0 ${corpus})
  else()
    set(exe ${target}_replay)
    rivage_add_executable(${exe} SOURCES ${target}_fuzzer.cc replay_main.cc LINK ${${target}_link})
    set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    set(replay ${exe} ${corpus})
  endif()
  add_test(NAME fuzz_corpus_${target} COMMAND ${replay})
  set_tests_properties(fuzz_corpus_${target} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
