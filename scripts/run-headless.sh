#!/usr/bin/env bash
# Runs a GUI program under a private Xvfb server (Debian's VTK renders through GLX only, which
# Qt's offscreen platform does not offer).
set -eu
export XDG_RUNTIME_DIR=$(mktemp -d /tmp/rivage-xdg.XXXXXX)
trap 'rm -rf "$XDG_RUNTIME_DIR"' EXIT
if [ -n "${DISPLAY:-}" ] && [ "${RIVAGE_FORCE_XVFB:-0}" != 1 ]; then
  "$@"
else
  xvfb-run -a -s "-screen 0 1280x800x24" "$@"
fi
