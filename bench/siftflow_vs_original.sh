#!/usr/bin/env bash
# Speed side by side, as whole processes: the original SIFT Flow release (Ce Liu, 2010, one
# thread; ../shared/reference/siftflow-original, built outside the project) against Rivage's
# default `rivage-cli register` (both flows, the consistency map, every output file) on the same
# frames (shipped in resources/) at 320x240 and 704x480, runs alternating (original, Rivage;
# original, baseline).
# Prints wall and CPU (user + sys) medians, peak RSS and the ratios, as a Markdown table, and
# the page size Rivage's runs faulted their fresh memory in with (report.json's fresh_pages).
#
#   nice bench/siftflow_vs_original.sh [RUNS]          (default 5 runs of each, per size)
#
# Environment: RIVAGE_BUILD (default build; needs rivage-cli and bench/resize_image), RIVAGE_CLI
# (the rivage-cli to time), RIVAGE_BASELINE_CLI (optional: an earlier build, timed in the same
# rotation as "baseline"),
# ORIGINAL (a built siftflow_ref; default: built from $SHARED/reference/siftflow-original into
# ORIGINAL_BUILD, default /tmp/siftflow-original, unless already there), SHARED (default
# ../shared), RIVAGE_ARGS (extra register options, e.g. "--no-multigrid"), PAIR (two frame
# names in the Symphony sample, default "0783 0785").
set -euo pipefail
RUNS=${1:-5}
BUILD=${RIVAGE_BUILD:-build}
CLI=${RIVAGE_CLI:-$BUILD/bin/rivage-cli}
RESIZE=$BUILD/bench/resize_image
SHARED=${SHARED:-../shared}
ORIGINAL_BUILD=${ORIGINAL_BUILD:-/tmp/siftflow-original}
ORIGINAL=${ORIGINAL:-$ORIGINAL_BUILD/siftflow_ref}
SYM=resources/data/symphony-sample/140106/0005
read -r FA FB <<<"${PAIR:-0783 0785}"
for f in "$CLI" "$RESIZE"; do [ -x "$f" ] || { echo "missing $f: build rivage-cli and resize_image" >&2; exit 2; }; done
if [ ! -x "$ORIGINAL" ]; then
  src=$SHARED/reference/siftflow-original
  [ -f "$src/build.sh" ] || { echo "no original release: set ORIGINAL or SHARED ($src/build.sh missing)" >&2; exit 2; }
  bash "$src/build.sh" "$ORIGINAL_BUILD" >&2
  ORIGINAL=$ORIGINAL_BUILD/siftflow_ref
fi
OUT=$(mktemp -d /tmp/rivage-vs-original.XXXXXX)
trap 'rm -rf "$OUT"' EXIT
# timed LABEL CMD...: one whole process, its wall time (from before the spawn to after the
# wait, to the microsecond: GNU time's %e has 10 ms, which at 320x240 moved the ratio between
# 19.5x and 21.7x), user and system time and peak RSS (kB) from wait4, appended to $OUT/times.
cat >"$OUT/timed.py" <<'PY'
import os, sys, time
label, argv = sys.argv[1], sys.argv[2:]
devnull = os.open(os.devnull, os.O_WRONLY)
start = time.perf_counter()
pid = os.posix_spawnp(argv[0], argv, os.environ, file_actions=[(os.POSIX_SPAWN_DUP2, devnull, 1)])
_, status, usage = os.wait4(pid, 0)
wall = time.perf_counter() - start
if status != 0:
    sys.exit("%s failed (status %d): %s" % (label, status, " ".join(argv)))
with open(os.environ["TIMES"], "a") as f:
    f.write("%s %.4f %.4f %.4f %d\n" % (label, wall, usage.ru_utime, usage.ru_stime, usage.ru_maxrss))
PY
timed() { TIMES="$OUT/times" python3 "$OUT/timed.py" "$@"; }

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load average at start $(cut -d' ' -f1-3 /proc/loadavg)"
echo "pair: $SYM/$FA.jpg -> $FB.jpg (PNG inputs, area-resized by resize_image), $RUNS runs each, alternating"
echo "rivage: $CLI register A B --out DIR --quiet ${RIVAGE_ARGS:-}; original: $ORIGINAL --quiet --out PREFIX A B"
for size in 320x240 704x480; do
  "$RESIZE" "$SYM/$FA.jpg" "$OUT/a$size.png" "$size"
  "$RESIZE" "$SYM/$FB.jpg" "$OUT/b$size.png" "$size"
  # Each Rivage run comes right after an original run, baseline included: a process that
  # follows another that freed huge pages a moment ago gets them cheaply, one that follows the
  # original gets pages the VM's host took back (docs/benchmarks.md), so "baseline right after
  # rivage" would favour the baseline.
  original_run() {
    timed "$size original" "$ORIGINAL" --quiet --out "$OUT/ref" "$OUT/a$size.png" "$OUT/b$size.png"
  }
  for ((i = 0; i < RUNS; ++i)); do
    original_run
    # shellcheck disable=SC2086  # RIVAGE_ARGS is a list of options
    timed "$size rivage" "$CLI" register "$OUT/a$size.png" "$OUT/b$size.png" --out "$OUT/reg" --quiet ${RIVAGE_ARGS:-}
    # The page size its fresh memory took (report.json's fresh_pages: PageSizeChoice).
    python3 -c 'import json, sys; print(sys.argv[2], json.load(open(sys.argv[1])).get("fresh_pages", {}).get("pages", "?"))' \
      "$OUT/reg/report.json" "$size" >>"$OUT/pages"
    if [ -n "${RIVAGE_BASELINE_CLI:-}" ]; then
      original_run
      timed "$size baseline" "$RIVAGE_BASELINE_CLI" register "$OUT/a$size.png" "$OUT/b$size.png" --out "$OUT/base" --quiet
    fi
  done
done
echo "load average at end $(cut -d' ' -f1-3 /proc/loadavg)"
echo "rivage's fresh pages (runs of each page size): $(sort "$OUT/pages" | uniq -c | awk '{printf "%s%s %d × %s", (NR > 1 ? ", " : ""), $2, $1, $3}')"
python3 - "$OUT/times" <<'PY'
import collections, statistics, sys
runs = collections.defaultdict(list)
for line in open(sys.argv[1]):
    f = line.split()
    if len(f) == 6:
        runs[(f[0], f[1])].append((float(f[2]), float(f[3]) + float(f[4]), int(f[5]) / 1024))
print("| size | program | wall median (min–max) | CPU median (min–max) | peak RSS median |")
print("| --- | --- | --- | --- | --- |")
med = {}
progs = [p for p in ("original", "rivage", "baseline") if ("320x240", p) in runs]
for size in ("320x240", "704x480"):
    for prog in progs:
        r = runs[(size, prog)]
        cols = [[x[i] for x in r] for i in range(3)]
        med[(size, prog)] = [statistics.median(c) for c in cols]
        print("| %s | %s | %.3f s (%.3f–%.3f) | %.3f s (%.3f–%.3f) | %.0f MB |" % (
            size, prog, med[(size, prog)][0], min(cols[0]), max(cols[0]), med[(size, prog)][1],
            min(cols[1]), max(cols[1]), med[(size, prog)][2]))
print()
print("| size | program | wall: original / it | CPU: original / it | peak RSS: it / original |")
print("| --- | --- | --- | --- | --- |")
for size in ("320x240", "704x480"):
    o = med[(size, "original")]
    for prog in progs[1:]:
        r = med[(size, prog)]
        print("| %s | %s | %.1f× | %.1f× | %.2f |" % (size, prog, o[0] / r[0], o[1] / r[1], r[2] / o[2]))
PY
