#!/usr/bin/env bash
# Regenerates the workstation screenshots of docs/images/ from a compare-built project (the
# demo project of scripts/demo.sh by default): one headless screenshot per raised panel, for pair K
# of the comparison of survey B onto survey A, and the flicker in French on the target phase.
# Usage: scripts/workstation-screenshots.sh [BUILD_DIR [PROJECT A B K]]
#   default: build, demo/demo.rivage, 140106 140314 (its first consecutive comparison), pair 40.
# The project is only read. A project compared before compare stored the cost matrix shows the
# alignment's path alone in the matrix panel until `rivage-cli compare PROJECT A B` runs again
# (it reuses every stored pair and adds the matrix).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
project=${2:-demo/demo.rivage}
a=${3:-140106}
b=${4:-140314}
k=${5:-40}
[ -f "$project" ] || { echo "workstation-screenshots: no $project (run scripts/demo.sh first)" >&2; exit 2; }
shot() {
  RIVAGE_FORCE_XVFB=1 scripts/run-headless.sh "$build/bin/rivage" "$project" --screenshot "$@" \
    --compare "$a" "$b" --pair "$k"
}
shot docs/images/workstation.png --view flicker
# The map, the timeline and the plots are on screen in every shot: --view map stands for them.
for v in map side matrix jobs; do
  shot "docs/images/workstation-$v.png" --view "$v"
done
shot docs/images/workstation-flicker-fr.png --view flicker --phase 1 --lang fr
