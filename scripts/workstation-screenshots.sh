#!/usr/bin/env bash
# Regenerates the workstation screenshots of docs/images/ from a tiny simulated project:
# simulate, project create, compare the first two surveys, then one headless screenshot per
# panel. Usage: scripts/workstation-screenshots.sh [BUILD_DIR] (default build).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
work=$(mktemp -d /tmp/rivage-shots.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$build/bin/rivage-cli" simulate --preset tiny --seed 7 --out "$work/sim" >/dev/null
mapfile -t s < <(find "$work/sim" -mindepth 1 -maxdepth 1 -type d -name '[0-9]*' | sort)
a=${s[0]##*/}; b=${s[1]##*/}
"$build/bin/rivage-cli" project create "$work/p.rivage" "$work/sim" >/dev/null
"$build/bin/rivage-cli" compare "$work/p.rivage" "$a" "$b" >/dev/null
for v in map timeline flicker side matrix jobs plots; do
  scripts/run-headless.sh "$build/bin/rivage" "$work/p.rivage" --screenshot "docs/images/workstation-$v.png" \
    --view "$v" --compare "$a" "$b" --pair 0
done
scripts/run-headless.sh "$build/bin/rivage" "$work/p.rivage" --screenshot docs/images/workstation-flicker-fr.png \
  --view flicker --compare "$a" "$b" --pair 0 --phase 1 --lang fr
