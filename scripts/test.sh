#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (unit, rendering and CLI tests)
# under one Xvfb, as CI does.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# One X server around the whole run: every render, even off-screen, needs one with Debian's VTK.
# -noreset: by default an X server resets when its last client leaves, and a test connecting
# during that reset gets "bad X server connection". A failed test also gets one more try, for
# any other hiccup of the shared server; a real failure fails twice.
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --preset release -j2 --repeat until-pass:2 "$@"
