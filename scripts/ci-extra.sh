#!/usr/bin/env bash
# CI's steps beyond README's test command (.ci/run runs them after scripts/test.sh):
#   1. clang-format over the tree (the repository's .clang-format), warnings as errors;
#   2. one clang build of the whole tree with ASan + UBSan, libFuzzer coverage and warnings as
#      errors (build-san/), and the whole test suite run under it, the GUI tests under Xvfb;
#   3. from the same build, each libFuzzer target run briefly from its corpus in tests/fuzz
#      (scripts/fuzz.sh); with fuzz but not sanitize, only the fuzz targets are built.
# One build serves 2 and 3 (the libraries carry -fsanitize=fuzzer-no-link; the fuzz targets
# link libFuzzer, the rest the sanitizer runtime). Measured cost: docs/robustness.md.
# RIVAGE_CI_STEPS=format,sanitize,fuzz picks steps; RIVAGE_FUZZ_SECONDS sets the smoke length
# per target (default 15); RIVAGE_SAN_BUILD the build folder (default build-san).
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${RIVAGE_CI_STEPS:-format,sanitize,fuzz}
jobs=$(nproc)
build=${RIVAGE_SAN_BUILD:-build-san}
bash scripts/install-deps.sh

if [[ $steps == *format* ]]; then
  echo "ci-extra: clang-format --dry-run -Werror"
  git ls-files '*.cc' '*.h' | xargs clang-format --dry-run -Werror
fi

if [[ $steps == *sanitize* || $steps == *fuzz* ]]; then
  echo "ci-extra: clang build with ASan + UBSan + libFuzzer coverage, -Werror ($build)"
  launcher=()
  [ -n "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] &&
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER="$CMAKE_CXX_COMPILER_LAUNCHER"
      -DCMAKE_C_COMPILER_LAUNCHER="$CMAKE_CXX_COMPILER_LAUNCHER")
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
    -DRIVAGE_SANITIZE=address,undefined -DRIVAGE_FUZZ=ON -DRIVAGE_WERROR=ON \
    -DRIVAGE_BUILD_BENCH=OFF
  if [[ $steps == *sanitize* ]]; then
    cmake --build "$build" -j"$jobs"
  else
    cmake --build "$build" -j"$jobs" --target fuzzers  # the fuzz smoke alone needs no more
  fi
fi

source scripts/sanitizer-env.sh

if [[ $steps == *sanitize* ]]; then
  echo "ci-extra: the whole test suite under ASan + UBSan"
  ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 1200
fi

if [[ $steps == *fuzz* ]]; then
  seconds=${RIVAGE_FUZZ_SECONDS:-15}
  for fuzzer in "$build"/fuzz/*_fuzzer; do
    t=$(basename "$fuzzer" _fuzzer)
    echo "ci-extra: fuzzing $t for $seconds s"
    # A crash, leak, timeout or sanitizer report makes the fuzzer exit non-zero: CI fails.
    RIVAGE_SAN_BUILD=$build bash scripts/fuzz.sh "$t" -max_total_time="$seconds" || {
      echo "ci-extra: fuzzer $t failed"
      exit 1
    }
  done
fi
echo "ci-extra: done"
