#!/usr/bin/env bash
# Produces the SIFT Flow tables of docs/benchmarks.md. Run from the project root after
# building rivage-cli and flow_bench (RIVAGE_BUILD, default build). Takes ~2 minutes.
set -euo pipefail
BUILD=${RIVAGE_BUILD:-build}
CLI=$BUILD/bin/rivage-cli
DATA=/usr/share/doc/opencv-doc/examples/data
SYM=${SYMPHONY:-resources/data/symphony-sample/140106/0005}  # the same frames ship here
OUT=$(mktemp -d /tmp/rivage-flow-tables.XXXXXX)
trap 'rm -rf "$OUT"' EXIT
echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"

# A mask over the lower two thirds of the frame (as shared/checks/siftflow.sh uses).
python3 - "$OUT/mask.png" <<'PY'
import struct, sys, zlib
w, h = 320, 240
rows = b"".join(b"\x00" + bytes(255 if y > h // 3 else 0 for x in range(w)) for y in range(h))
def chunk(k, b): return struct.pack(">I", len(b)) + k + b + struct.pack(">I", zlib.crc32(k + b))
open(sys.argv[1], "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
                              + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))
PY

echo "## aloe 320x240, no mask"
"$CLI" register "$DATA/aloeL.jpg" "$DATA/aloeR.jpg" --size 320x240 --out "$OUT/a" --bench --runs 3 \
  --truth-disparity "$DATA/aloeGT.png"
echo "## aloe 320x240, mask = lower two thirds"
"$CLI" register "$DATA/aloeL.jpg" "$DATA/aloeR.jpg" --size 320x240 --mask "$OUT/mask.png" --out "$OUT/m" \
  --bench --runs 3 --truth-disparity "$DATA/aloeGT.png"
echo "## aloe 320x240, original schedule (every iteration)"
"$CLI" register "$DATA/aloeL.jpg" "$DATA/aloeR.jpg" --size 320x240 --patience 0 --out "$OUT/p" --quiet
# The acceptance checks' evaluator, when the shared folder is there (not in a clean clone).
if [ -f "${SHARED:-../shared}/checks/flow_eval.py" ]; then
  python3 "${SHARED:-../shared}/checks/flow_eval.py" "$OUT/p/flow.flo" --disparity "$DATA/aloeGT.png"
fi
python3 -c "import json; d=json.load(open('$OUT/p/report.json')); print('energy', d['energy'], 'iterations', [l['iterations'] for l in d['levels']])"
echo "## symphony 704x480, frames 0783 -> 0784"
"$CLI" register "$SYM/0783.jpg" "$SYM/0784.jpg" --out "$OUT/s" --bench --runs 1

echo "## whole process: wall s, CPU s (user+sys), peak RSS kB; 5 runs each, interleaved with the"
echo "## baseline binary RIVAGE_BASELINE_CLI when given (e.g. a build of the previous commit)"
# $1 label, then the command line after the binary.
time_runs() {
  local label=$1; shift
  for bin in "$CLI" ${RIVAGE_BASELINE_CLI:-}; do
    local name=rivage; [ "$bin" = "$CLI" ] || name=baseline
    for i in 1 2 3 4 5; do
      /usr/bin/time -f "$label $name %e %U %S %M" "$bin" "$@" --out "$OUT/t" --quiet >/dev/null
    done
  done 2>&1 | awk '{ printf "%s %s wall %.2f s cpu %.2f s %d kB\n", $1, $2, $3, $4 + $5, $6 }'
}
time_runs "320x240-aloe" register "$DATA/aloeL.jpg" "$DATA/aloeR.jpg" --size 320x240
time_runs "320x240-symphony" register "$SYM/0783.jpg" "$SYM/0784.jpg" --size 320x240
time_runs "704x480-symphony" register "$SYM/0783.jpg" "$SYM/0784.jpg"
time_runs "704x480-symphony-1core-fwd" register "$SYM/0783.jpg" "$SYM/0784.jpg" --threads 1 --no-consistency
for i in 1 2 3; do /usr/bin/time -f "startup only (rivage-cli --help) %e s %U+%S cpu" "$CLI" --help >/dev/null; done

echo "## symphony consecutive frames: energy, normalised energy, consistency, flow_s"
for size in 704x480 320x240; do
  prev=""
  for f in "$SYM"/0*.jpg; do
    if [ -n "$prev" ]; then
      "$CLI" register "$prev" "$f" --size $size --out "$OUT/c" --quiet >/dev/null
      python3 -c "import json,sys; d=json.load(open('$OUT/c/report.json')); print('$size', '$(basename "$prev")->$(basename "$f")', '%.4g' % d['energy'], '%.1f' % d['normalized_energy'], '%.3f' % d['consistency'], '%.3f' % d['flow_s'])"
    fi
    prev=$f
  done
done

echo "## Google Benchmark"
"$BUILD/bench/flow_bench" --benchmark_min_time=0.5
