#!/usr/bin/env bash
# Instructions per controller step of the generated header, counted by callgrind
# (repeatable, unlike time): the difference between 101,000 and 1,000 steps,
# divided by 100,000, so start-up and the ring's set-up cancel out.
#   bench/count_instructions.sh [BUILD_DIR]      (default: build)
set -euo pipefail
build=${1:-build}
loop=$build/bench/step_loop
count() {
  local log
  log=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$loop" "$1" 2>&1 >/dev/null)
  if grep -q "SIGILL" <<<"$log"; then return 1; fi
  sed -n 's/.*Collected : \([0-9]*\).*/\1/p' <<<"$log"
}
small=$(count 1000 || true)
large=$(count 101000 || true)
if [ -z "$small" ] || [ -z "$large" ]; then
  echo "callgrind could not run $loop (valgrind does not emulate AVX-512: count a build without FUZZC_NATIVE)" >&2
  exit 1
fi
flags=baseline; grep -q "^FUZZC_NATIVE:BOOL=ON" "$build/CMakeCache.txt" && flags=-march=native
echo "instructions per step: $(( (large - small) / 100000 )) ($loop, $flags)"
