#!/usr/bin/env bash
# Runs clang-tidy (the checked-in .clang-tidy) over Follicle's own sources: libhair, vtkHairWidgets,
# app and data/generator, not tests or generated code. Exits non-zero if it reports anything.
#   scripts/clang-tidy.sh [BUILD_DIR=build/release] [FILE_REGEX]
# BUILD_DIR must hold compile_commands.json (every configure writes one). On 2 cores a full run
# takes about 3 minutes (55 files); pass a regex to check fewer files.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/release}"
filter="${2:-.}"
if ! command -v run-clang-tidy >/dev/null; then
  echo "clang-tidy.sh: run-clang-tidy not found: run scripts/install-deps.sh as root" >&2
  exit 2
fi
if [ ! -f "$build/compile_commands.json" ]; then
  echo "clang-tidy.sh: $build/compile_commands.json not found: configure first" >&2
  exit 2
fi
# The project's translation units, from the compile database.
mapfile -t files < <(python3 - "$build/compile_commands.json" "$PWD" "$filter" <<'PY'
import json, re, sys
db, root, pattern = sys.argv[1], sys.argv[2], re.compile(sys.argv[3])
seen = set()
for entry in json.load(open(db)):
    f = entry["file"]
    rel = f[len(root) + 1:] if f.startswith(root + "/") else f
    if re.match(r"(libhair|vtkHairWidgets|app|data/generator)/", rel) and pattern.search(rel) \
            and rel not in seen:
        seen.add(rel)
        print(rel)
PY
)
[ ${#files[@]} -gt 0 ] || { echo "clang-tidy.sh: no files match" >&2; exit 2; }
echo "clang-tidy.sh: ${#files[@]} files" >&2
log="$build/clang-tidy.log"
# GCC-only warning flags in the database are not errors for clang-tidy.
# Its status is non-zero on a compile error or a crash, not on warnings: both are checked.
status=0
run-clang-tidy -quiet -p "$build" -j "$(nproc)" -extra-arg=-Wno-unknown-warning-option \
  "${files[@]/#/$PWD/}" > "$log.raw" 2>&1 || status=$?
sed -e 's/\x1b\[[0-9;]*m//g' "$log.raw" > "$log"
rm -f "$log.raw"
if grep -E "(warning|error): " "$log" | grep -v "clang-diagnostic-unused-command-line-argument" \
    | sort -u > "$log.findings" && [ -s "$log.findings" ]; then
  cat "$log.findings"
  echo "clang-tidy.sh: $(wc -l < "$log.findings") findings (full output: $log)" >&2
  exit 1
fi
if [ "$status" -ne 0 ]; then
  echo "clang-tidy.sh: run-clang-tidy failed (status $status) without a finding: see $log" >&2
  exit 1
fi
echo "clang-tidy.sh: clean" >&2
