#!/usr/bin/env bash
# Builds libhair and its unit tests with AddressSanitizer + UndefinedBehaviorSanitizer and runs
# them (CI runs this after the main suite).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan -j2
