# Sourced by scripts/ci-extra.sh and scripts/fuzz.sh: the sanitizer runtime options of CI's
# sanitizer suite and fuzz runs (a variable already set is kept). Leaks inside the system's
# GL/X/font libraries and one string check inside libxkbcommon-x11 (not ours) are listed in the
# suppressions (tests/sanitizer/lsan.supp, asan.supp).
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:suppressions=$root/tests/sanitizer/asan.supp}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
