#!/usr/bin/env bash
# The change candidates measured on simulated comparisons with many planted changes in view:
# for each seed, two tiny-preset surveys (140616, 140707) with EXTRA more changes planted along
# the stretch (`simulate --extra-changes`: one every 9 m, object added, shrub gone, object
# removed, shrub grown, tree fallen), a project and the whole comparison as `rivage-cli compare`
# makes it (SLAM, coarse alignment, view set, SIFT Flow), then `change_eval --project` over all
# the comparisons: recall of the in-view changes among the top 5/10/20 candidates and the
# precision of those, per comparison and overall, for each variant of the options (docs/changes.md).
#
#   nice bench/change_eval_sim.sh [OUT_DIR]     (default /tmp/rivage-change-eval)
#
# Environment: RIVAGE_BUILD (default build; needs bin/rivage-cli and bench/change_eval), SEEDS
# (default "1 3 7"), EXTRA (default 10), TOPS (default 5,10,20), VARIANTS (newline-separated
# change_eval --variant specs; default "first" and "default"). A seed's project already built
# in OUT_DIR is reused (delete the folder to rebuild it).
set -euo pipefail
BUILD=${RIVAGE_BUILD:-build}
CLI=$BUILD/bin/rivage-cli
EVAL=$BUILD/bench/change_eval
OUT=${1:-/tmp/rivage-change-eval}
SEEDS=${SEEDS:-"1 3 7"}
EXTRA=${EXTRA:-10}
TOPS=${TOPS:-5,10,20}
VARIANTS=${VARIANTS:-$'first\ndefault'}
for f in "$CLI" "$EVAL"; do [ -x "$f" ] || { echo "missing $f: build rivage-cli and change_eval" >&2; exit 2; }; done
mkdir -p "$OUT"
projects=()
for seed in $SEEDS; do
  dir=$OUT/seed$seed
  if [ ! -f "$dir/done" ]; then
    rm -rf "$dir"
    mkdir -p "$dir"
    start=$(date +%s)
    "$CLI" simulate --preset tiny --seed "$seed" --extra-changes "$EXTRA" --out "$dir/sim" >"$dir/simulate.log" 2>&1
    "$CLI" project create "$dir/p.rivage" "$dir/sim" >"$dir/project.log" 2>&1
    "$CLI" compare "$dir/p.rivage" 140616 140707 --json >"$dir/compare.json" 2>"$dir/compare.log"
    echo "seed $seed: simulated and compared in $(( $(date +%s) - start )) s" >&2
    touch "$dir/done"
  fi
  projects+=(--project "$dir/p.rivage")
done
variants=()
while IFS= read -r v; do [ -n "$v" ] && variants+=(--variant "$v"); done <<<"$VARIANTS"
echo "nproc $(nproc), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "seeds $SEEDS, $EXTRA extra changes each"
"$EVAL" "${projects[@]}" --top "$TOPS" "${variants[@]}"
