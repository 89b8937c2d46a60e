#!/usr/bin/env bash
# Instructions per evaluation on fuzzylite's 18 examples, counted by callgrind (repeatable,
# unlike time): fuzzylite 6's Engine::process, the generated header one evaluation at a time,
# and its batch per state. Each is the difference between runs of 2N and N iterations, divided
# by N, so start-up, reading the examples and the benchmark library cancel out.
#   bench/count_example_instructions.sh [BUILD_DIR] [EXAMPLE_REGEX]     (default: build, all)
set -euo pipefail
build=${1:-build}
only=${2:-.}
binary=$build/bench/examples_bench
rows=1024  # the .fld grid's inputs per batch call
count() {  # count BENCHMARK ITERATIONS
  local log
  log=$(FUZZC_BENCH_ITERATIONS=$2 valgrind --tool=callgrind --callgrind-out-file=/dev/null "$binary" \
    --benchmark_filter="^$1(/iterations:[0-9]+)?$" 2>&1 >/dev/null)
  sed -n 's/.*Collected : \([0-9]*\).*/\1/p' <<<"$log"
}
per() {  # per BENCHMARK ITERATIONS DIVISOR
  local small large
  small=$(count "$1" "$2")
  large=$(count "$1" $(($2 * 2)))
  echo $(((large - small) / ($2 * $3)))
}
echo "| example | fuzzylite 6 | header | batch (per state) | fuzzylite / header |"
echo "|---|---:|---:|---:|---:|"
"$binary" --benchmark_list_tests | sed -n 's|^example/\(.*\)/header$|\1|p' | grep -E "$only" | while read -r example; do
  name=$(sed 's/[.]/[.]/g' <<<"$example")
  fuzzylite=$(per "example/$name/fuzzylite" 1024 1)
  header=$(per "example/$name/header" 4096 1)
  batch=$(per "example/$name/batch" 4 $rows)
  echo "| $example | $fuzzylite | $header | $batch | $(awk "BEGIN { printf \"%.1f×\", $fuzzylite / $header }") |"
done
