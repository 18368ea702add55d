#!/usr/bin/env bash
# Refreshes translations/*.ts from every tr() in the GUI sources (run after changing strings).
# rivage_en.ts holds only the English plural forms ("1 frame", "2 frames").
set -eu
cd "$(dirname "$0")/.."
lupdate=/usr/lib/qt6/bin/lupdate
$lupdate -I . -locations relative -no-obsolete app/gui widgets -ts translations/rivage_fr.ts
$lupdate -I . -locations relative -no-obsolete -pluralonly app/gui widgets -ts translations/rivage_en.ts
