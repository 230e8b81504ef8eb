#!/usr/bin/env bash
# Configures and builds Follicle (release preset) after making sure its packages are present.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
