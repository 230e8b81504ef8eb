#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (unit, rendering and CLI tests)
# under one Xvfb, as CI does.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# One X server around the whole run: every render, even off-screen, needs one with Debian's VTK.
# Renders take turns on it (RESOURCE_LOCK x_display); a test that fails is run once more, because
# a loaded Xvfb has been seen to refuse a connection ("bad X server connection"). A real failure
# fails twice.
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset release -j2 --repeat until-pass:2 "$@"
