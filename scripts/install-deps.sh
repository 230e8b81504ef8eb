#!/usr/bin/env bash
# Installs every Debian 12 package Follicle needs to build, test and run, and unpacks the test
# meshes shipped by libcgal-demo. Non-interactive and idempotent: fast when all is present.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config git
  libvtk9-dev libvtk9-qt-dev
  libcgal-dev libcgal-demo libeigen3-dev libgmp-dev libmpfr-dev
  libopenimageio-dev openimageio-tools
  qtbase5-dev libqt5opengl5-dev
  libglm-dev libtbb-dev libcli11-dev
  nlohmann-json3-dev zlib1g-dev
  libpng-dev # PNG maps (libhair/src/io/PngCodec.cpp); OpenImageIO does the other formats
  libembree-dev # the path tracer (libhair/src/render)
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth libgl1-mesa-dri mesa-utils
  imagemagick # tests/unit/io/test_image_io.cpp makes palette and interlaced PNGs with convert
  xdotool # tests/gui/startup_failure.sh answers the app's message as a person would
  clang-tidy clang-format # scripts/clang-tidy.sh and scripts/check-format.sh, which CI runs
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install-deps: missing packages (${missing[*]}); run this script as root" >&2
    exit 1
  fi
  echo "install-deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
echo "install-deps: all packages present" >&2
