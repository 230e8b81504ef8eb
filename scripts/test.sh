#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (unit, rendering and CLI tests)
# under one Xvfb, as CI does.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# One X server around the whole run: every render, even off-screen, needs one with Debian's VTK.
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset release -j2 "$@"
