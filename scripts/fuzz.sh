#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, ASan + UBSan) and runs each in turn.
#   scripts/fuzz.sh [SECONDS_PER_TARGET=600] [TARGET...]     (targets: style off image)
# Each fuzzer starts from the seed corpus tests/fuzz/corpus/<target> and keeps what it finds in
# $FUZZ_BUILD/corpus/<target>; crashes land in $FUZZ_BUILD/artifacts/<target>/. Copy a crash into
# tests/fuzz/regressions/<target>/ once it is fixed: the fuzz.replay_<target> test then runs it.
# FUZZ_BUILD (default build/fuzz) picks another build folder, configured like the preset.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-600}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(style off image)
build="${FUZZ_BUILD:-build/fuzz}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  if [ "$build" = build/fuzz ]; then
    cmake --preset fuzz >/dev/null
  else
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
      -DCMAKE_CXX_COMPILER=clang++ -DFOLLICLE_BUILD_FUZZERS=ON -DFOLLICLE_BUILD_VTK=OFF \
      -DFOLLICLE_BUILD_BENCHMARKS=OFF >/dev/null
  fi
fi
ninja -C "$build" "${targets[@]/#/fuzz_}"
for t in "${targets[@]}"; do
  mkdir -p "$build/corpus/$t" "$build/artifacts/$t"
  echo "fuzz: $t for ${seconds}s" >&2
  # fast_unwind_on_malloc=0: full stacks through the uninstrumented libraries, so the leak
  # suppressions of tests/lsan.supp match. A timeout of 10 s per input: mesh preparation of a hostile soup must not hang either.
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0" \
  LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    nice -n 19 "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/$t/" \
      "$build/corpus/$t" "tests/fuzz/corpus/$t" > "$build/fuzz_$t.log" 2>&1 ||
    { echo "fuzz: $t stopped on a finding; see $build/fuzz_$t.log and $build/artifacts/$t/" >&2
      status=1; }
  grep -E "ERROR|SUMMARY|stat::|Done" "$build/fuzz_$t.log" | tail -n 12 >&2
done
exit "${status:-0}"
