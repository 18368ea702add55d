#!/usr/bin/env bash
# The SIFT Flow accuracy table on hard pairs (docs/benchmarks.md, "Against the original
# release"): graffiti graf1 -> graf3 (homography truth), aloe (disparity truth) and the photos
# warped by bench/hard_pairs, registered at 320x240 by the original release (one thread) and by
# Rivage (forward flow only: register --no-consistency) under its default and each variant,
# scored by ../shared/checks/flow_eval.py; OpenCV's DIS and DeepFlow from register --bench
# where a truth .flo exists. Prints "within 3 px (median EPE)" as a Markdown table.
#
#   SHARED=../shared bench/flow_hard_table.sh ["NAME=OPTIONS" ...]
#     e.g. bench/flow_hard_table.sh "release-model=--release-model" "5 levels=--levels 5"
#
# Environment: RIVAGE_BUILD (default build; rivage-cli, bench/resize_image, bench/hard_pairs),
# ORIGINAL (a built siftflow_ref; default /tmp/siftflow-original/siftflow_ref, built from
# $SHARED/reference/siftflow-original when missing; the column is left out without it).
set -euo pipefail
BUILD=${RIVAGE_BUILD:-build}
CLI=$BUILD/bin/rivage-cli
SHARED=${SHARED:-../shared}
EVAL=$SHARED/checks/flow_eval.py
DATA=/usr/share/doc/opencv-doc/examples/data
ORIGINAL=${ORIGINAL:-/tmp/siftflow-original/siftflow_ref}
for f in "$CLI" "$BUILD/bench/resize_image" "$BUILD/bench/hard_pairs" "$EVAL"; do
  [ -e "$f" ] || { echo "missing $f" >&2; exit 2; }
done
if [ ! -x "$ORIGINAL" ] && [ -f "$SHARED/reference/siftflow-original/build.sh" ]; then
  bash "$SHARED/reference/siftflow-original/build.sh" "$(dirname "$ORIGINAL")" >&2
fi
OUT=$(mktemp -d /tmp/rivage-hard-table.XXXXXX)
trap 'rm -rf "$OUT"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"

# name, A, B, how flow_eval scores it
"$BUILD/bench/resize_image" "$DATA/graf1.png" "$OUT/graf_a.png" 320x240
"$BUILD/bench/resize_image" "$DATA/graf3.png" "$OUT/graf_b.png" 320x240
"$BUILD/bench/resize_image" "$DATA/aloeL.jpg" "$OUT/aloe_a.png" 320x240
"$BUILD/bench/resize_image" "$DATA/aloeR.jpg" "$OUT/aloe_b.png" 320x240
{
  echo "graffiti $OUT/graf_a.png $OUT/graf_b.png --homography $DATA/H1to3p.xml 800 640"
  echo "aloe $OUT/aloe_a.png $OUT/aloe_b.png --disparity $DATA/aloeGT.png"
  "$BUILD/bench/hard_pairs" "$OUT" . | awk '{ print $1, $2, $3, "--flo", $4 }'
} >"$OUT/pairs"

score() {  # FLOW.flo EVAL-ARGS...
  python3 "$EVAL" "$@" | python3 -c \
    "import json,sys; d=json.load(sys.stdin); print('%.3f (%.2f)' % (d['within_3px'], d['median_epe']))"
}
columns=()
[ -x "$ORIGINAL" ] && columns+=("original release")
columns+=("Rivage default")
for v in "$@"; do columns+=("${v%%=*}"); done
columns+=("OpenCV DIS" "OpenCV DeepFlow")
printf '| pair |'; printf ' %s |' "${columns[@]}"; echo
printf '| --- |'; printf ' --- |%.0s' "${columns[@]}"; echo
while read -r name a b how truth rest; do
  row=("$name")
  if [ -x "$ORIGINAL" ]; then
    "$ORIGINAL" --quiet --out "$OUT/ref" "$a" "$b" >/dev/null
    row+=("$(score "$OUT/ref.flo" "$how" "$truth" $rest)")
  fi
  for v in "default=" "$@"; do
    # shellcheck disable=SC2086  # OPTIONS is a list of options
    "$CLI" register "$a" "$b" --out "$OUT/reg" --force --quiet --no-consistency ${v#*=} >/dev/null
    row+=("$(score "$OUT/reg/flow.flo" "$how" "$truth" $rest)")
  done
  dis="–" deep="–"
  if [ "$how" != --homography ]; then
    opt=--truth-flo; [ "$how" = --disparity ] && opt=--truth-disparity
    "$CLI" register "$a" "$b" --out "$OUT/bench" --force --bench --runs 1 "$opt" "$truth" >/dev/null
    read -r dis deep < <(python3 -c "
import json; d = {r['method']: r for r in json.load(open('$OUT/bench/report.json'))['bench']}
f = lambda m: '%.3f (%.2f)' % (d[m]['within_3px'], d[m]['median_epe']) if m in d else '–'
print(f('opencv-dis-medium').replace(' ', '_'), f('opencv-deepflow').replace(' ', '_'))")
  fi
  row+=("${dis//_/ }" "${deep//_/ }")
  printf '|'; printf ' %s |' "${row[@]}"; echo
done <"$OUT/pairs"
