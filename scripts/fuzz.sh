#!/usr/bin/env bash
# Runs one libFuzzer target of a RIVAGE_FUZZ build from its corpus, as CI's fuzz smoke and the
# long runs of docs/robustness.md do:
#   scripts/fuzz.sh TARGET [libFuzzer flags...]     e.g. scripts/fuzz.sh flo_reader -runs=10000000
# The corpus (tests/fuzz/corpus/TARGET) is copied to a scratch folder on $TMPDIR (/dev/shm when
# it exists: the project opener writes its input to a file), so the tree is never written; the
# target's -max_len comes from tests/fuzz/TARGET.options. A crash, leak, timeout or sanitizer
# report exits non-zero, its input kept as $RIVAGE_FUZZ_ARTIFACTS/TARGET-crash-* (default: the
# scratch folder's parent). RIVAGE_SAN_BUILD: the build folder (default build-san);
# RIVAGE_FUZZ_KEEP=DIR: copy the corpus as the run left it (new inputs included) to DIR;
# RIVAGE_FUZZ_LOG=FILE: keep libFuzzer's whole output there.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 1 ] || {
  echo "usage: scripts/fuzz.sh TARGET [libFuzzer flags...]" >&2
  exit 2
}
target=$1
shift
build=${RIVAGE_SAN_BUILD:-build-san}
fuzzer=$build/fuzz/${target}_fuzzer
options=tests/fuzz/$target.options
[ -x "$fuzzer" ] || {
  echo "fuzz.sh: no $fuzzer (configure with -DRIVAGE_FUZZ=ON, see docs/robustness.md)" >&2
  exit 2
}
max_len=$(sed -n 's/^max_len *= *//p' "$options")
[ -n "$max_len" ] || {
  echo "fuzz.sh: $options names no max_len" >&2
  exit 2
}
source scripts/sanitizer-env.sh
[ -d /dev/shm ] && [ -w /dev/shm ] && export TMPDIR=${TMPDIR:-/dev/shm}
work=$(mktemp -d "${TMPDIR:-/tmp}/rivage-fuzz-$target.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir "$work/corpus"
cp tests/fuzz/corpus/"$target"/* "$work/corpus/"
artifacts=${RIVAGE_FUZZ_ARTIFACTS:-$(dirname "$work")}
log=${RIVAGE_FUZZ_LOG:-$work/log}
# -jobs/-workers are left out: one process, so that a shared machine keeps its other core.
status=0
"$fuzzer" "$work/corpus" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$artifacts/$target-" -print_final_stats=1 "$@" >"$log" 2>&1 || status=$?
grep -E '^#[0-9]+ +(INITED|DONE)|^stat::|^Done' "$log" || true
if [ -n "${RIVAGE_FUZZ_KEEP:-}" ]; then
  mkdir -p "$RIVAGE_FUZZ_KEEP"
  cp "$work/corpus"/* "$RIVAGE_FUZZ_KEEP/"
fi
if [ "$status" -ne 0 ]; then
  tail -n 60 "$log"
  echo "fuzz.sh: $target failed (exit $status); input under $artifacts/$target-*" >&2
fi
exit "$status"
