#!/usr/bin/env bash
# The main job: builds Follicle, grows the default style (a full beard) on the default head
# (libcgal-demo's head.off, prepared) and renders it to follicle.png. Headless: uses Xvfb when
# there is no display.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
out="${1:-follicle.png}"
cmd=(build/release/app/follicle-cli grow --mesh build/release/meshes/head.off
  --style data/styles/full-beard/style.json --render "$out" --size 800x800
  --stats follicle-stats.json)
if [ -n "${DISPLAY:-}" ]; then
  "${cmd[@]}"
else
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "${cmd[@]}"
fi
echo "Rendered $out (statistics in follicle-stats.json)"
