#!/usr/bin/env bash
# README's first command: install, build, make the demo project if it is missing, and open
# the workstation on it. Without a display it says so and writes a screenshot instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
demo=resources/data/symphony-sample/140106
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/bin/rivage "$demo" "$@"
fi
shot=$PWD/rivage-demo.png
echo "demo: no display here; rendering the workstation on $demo to $shot instead"
XDG_RUNTIME_DIR=$(mktemp -d) xvfb-run -a -s "-screen 0 1280x800x24" build/bin/rivage "$demo" --screenshot "$shot" "$@"
