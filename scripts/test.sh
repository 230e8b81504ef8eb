#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (unit, rendering and CLI
# tests), as CI does. Every test that renders starts an X server of its own
# (tests/support/run-with-xvfb.sh), so ctest needs none around it. No test is retried: a test
# that fails once has failed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --preset release -j2 "$@"
