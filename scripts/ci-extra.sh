#!/usr/bin/env bash
# CI's steps beyond README's test command (.ci/run runs them after scripts/test.sh):
#   1. clang-format over the tree (the repository's .clang-format), warnings as errors;
#   2. the whole tree built with ASan + UBSan (gcc) and warnings as errors, and the whole test
#      suite run under them, the GUI tests under Xvfb as usual;
#   3. the libFuzzer targets (clang) built and each run briefly over its corpus.
# Budget (docs/robustness.md): about 35 min on 2 cores after scripts/test.sh.
# RIVAGE_CI_STEPS=format,sanitize,fuzz picks steps; RIVAGE_FUZZ_SECONDS sets the smoke length.
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${RIVAGE_CI_STEPS:-format,sanitize,fuzz}
jobs=$(nproc)
bash scripts/install-deps.sh

if [[ $steps == *format* ]]; then
  echo "ci-extra: clang-format --dry-run -Werror"
  git ls-files '*.cc' '*.h' | xargs clang-format --dry-run -Werror
fi

if [[ $steps == *sanitize* ]]; then
  echo "ci-extra: ASan + UBSan build and test suite"
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DRIVAGE_SANITIZE=address,undefined -DRIVAGE_WERROR=ON -DRIVAGE_BUILD_BENCH=OFF
  cmake --build build-asan -j"$jobs"
  # Leaks inside the system's GL/X/font libraries (not ours) are listed in the suppressions.
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1200
fi

if [[ $steps == *fuzz* ]]; then
  echo "ci-extra: libFuzzer smoke"
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DRIVAGE_FUZZ=ON \
    -DRIVAGE_SANITIZE=address,undefined -DRIVAGE_BUILD_GUI=OFF -DRIVAGE_BUILD_BENCH=OFF
  targets=$(sed -n 's/^ *\(.*\)_fuzzer\.cc.*/\1/p' <(ls tests/fuzz))
  cmake --build build-fuzz -j"$jobs" --target $(for t in $targets; do echo "${t}_fuzzer"; done)
  for t in $targets; do
    work=$(mktemp -d)
    cp tests/fuzz/corpus/"$t"/* "$work"/
    echo "ci-extra: fuzzing $t for ${RIVAGE_FUZZ_SECONDS:-20} s"
    build-fuzz/fuzz/"${t}"_fuzzer "$work" -max_total_time="${RIVAGE_FUZZ_SECONDS:-20}" \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 2>&1 | tail -n 12
    rm -rf "$work"
  done
fi
echo "ci-extra: done"
