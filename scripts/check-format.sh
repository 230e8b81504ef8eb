#!/usr/bin/env bash
# Fails when a tracked C++ file does not follow .clang-format (what CI checks).
# Fix with: git ls-files '*.cpp' '*.cxx' '*.h' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files -z '*.cpp' '*.cxx' '*.h' | xargs -0 clang-format --dry-run --Werror
echo "check-format: every C++ file follows .clang-format"
