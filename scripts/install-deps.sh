#!/usr/bin/env bash
# Installs every Debian 12 package Rivage needs to build, test and run.
# Idempotent and non-interactive: safe to re-run; installs only what is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config python3 git
  qt6-base-dev libqt6opengl6-dev qt6-svg-dev qt6-tools-dev qt6-l10n-tools libqt6sql6-sqlite
  libvtk9-dev libqcustomplot-dev libceres-dev libopencv-dev libopencv-contrib-dev
  libeigen3-dev libsqlite3-dev libjpeg-dev libpng-dev libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libproj-dev proj-data libgif-dev libcli11-dev
  clang libclang-rt-14-dev libomp-dev clang-format
  xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)

if [ "${#missing[@]}" -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all packages present"
fi

# Real images with ground truth (Middlebury "aloe" stereo pair and others) for the
# registration tests. Only the data folder of Debian's opencv-doc is unpacked, not the
# whole 340 MB documentation.
data=/usr/share/doc/opencv-doc/examples/data
if [ ! -f "$data/aloeGT.png" ]; then
  echo "install-deps: unpacking opencv-doc sample data into $data"
  tmp=$(mktemp -d)
  (cd "$tmp" && apt-get download opencv-doc >/dev/null 2>&1) || {
    "${sudo_cmd[@]}" apt-get update -q
    (cd "$tmp" && apt-get download opencv-doc)
  }
  dpkg-deb --fsys-tarfile "$tmp"/opencv-doc_*.deb |
    "${sudo_cmd[@]}" tar -x -C / --wildcards './usr/share/doc/opencv-doc/examples/data/*'
  rm -rf "$tmp"
fi
echo "install-deps: done"
