#!/usr/bin/env bash
# README's first command: install, build, make the demo project if it is missing (simulated
# surveys of a lake across a year, with ground truth, each with its SLAM map, and a project
# file with the comparisons of consecutive surveys), and open the workstation on it.
# Without a display it says so and writes a screenshot instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
demo=${RIVAGE_DEMO_DIR:-$PWD/demo}
cli=build/bin/rivage-cli
if [ ! -f "$demo/.complete" ]; then
  echo "demo: simulating the demo project into $demo (a few minutes, once)"
  rm -rf "$demo"
  "$cli" simulate --preset demo --out "$demo"
  for survey in "$demo"/[0-9][0-9][0-9][0-9][0-9][0-9]; do
    echo "demo: SLAM on survey ${survey##*/}"
    "$cli" slam "$survey" --out "$survey/slam"
  done
  touch "$demo/.complete"
fi
# The project file with the comparisons of consecutive surveys; an interrupted run resumes
# (compare reuses every pair already stored).
project=$demo/demo.rivage
if [ ! -f "$demo/.compared" ]; then
  [ -f "$project" ] || "$cli" project create "$project" "$demo"
  echo "demo: comparing consecutive surveys into $project (once)"
  # Exit code 1: done, some pair could not be registered (listed); the rest is stored.
  "$cli" compare "$project" --consecutive || [ $? -eq 1 ]
  touch "$demo/.compared"
fi
demo=$project
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/bin/rivage "$demo" "$@"
fi
shot=$PWD/rivage-demo.png
echo "demo: no display here; rendering the workstation on $demo to $shot instead"
XDG_RUNTIME_DIR=$(mktemp -d) xvfb-run -a -s "-screen 0 1280x800x24" build/bin/rivage "$demo" --screenshot "$shot" "$@"
