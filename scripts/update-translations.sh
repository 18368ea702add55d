#!/usr/bin/env bash
# Refreshes translations/*.ts from every tr() in the GUI sources (run after changing strings).
set -eu
cd "$(dirname "$0")/.."
/usr/lib/qt6/bin/lupdate -locations relative -no-obsolete app/gui widgets -ts translations/rivage_fr.ts
