#!/usr/bin/env bash
# The main job: builds Follicle and opens the styling app on the default head (libcgal-demo's
# head.off, prepared) with the default style (a full beard). Headless (no DISPLAY), it runs the
# app under Xvfb, renders the main window to follicle.png and exits.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
app=build/release/app/gui/follicle
if [ -n "${DISPLAY:-}" ]; then
  exec "$app" "$@"
fi
out="${1:-follicle.png}"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$app" --screenshot "$out" --size 1280x860
echo "No display: rendered the app's main window to $out"
