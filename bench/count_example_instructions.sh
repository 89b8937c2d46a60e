#!/usr/bin/env bash
# Instructions per evaluation on fuzzylite's 18 examples, counted by callgrind (repeatable,
# unlike time): fuzzylite 6's Engine::process, the generated header one evaluation at a time
# (and how many of those are in the C library: exp, pow, log, cos), and its batch per state.
# Each is the difference between runs of 2N and N iterations, divided by N, so start-up,
# reading the examples and the benchmark library cancel out.
#   bench/count_example_instructions.sh [BUILD_DIR] [EXAMPLE_REGEX]     (default: build, all)
set -euo pipefail
build=${1:-build}
only=${2:-.}
binary=$build/bench/examples_bench
rows=1024  # the .fld grid's inputs per batch call
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
count() {  # count BENCHMARK ITERATIONS: "all libm", instructions in the whole run and in libm
  FUZZC_BENCH_ITERATIONS=$2 valgrind --tool=callgrind --callgrind-out-file="$work/out" "$binary" \
    --benchmark_filter="^$1(/iterations:[0-9]+)?$" >/dev/null 2>&1
  callgrind_annotate --threshold=100 "$work/out" |
    awk '/PROGRAM TOTALS/ { gsub(",", "", $1); all = $1 } /libm\.so/ { gsub(",", "", $1); libm += $1 } END { print all, libm + 0 }'
}
per() {  # per BENCHMARK ITERATIONS DIVISOR: "all libm" per item
  local small large
  read -r -a small <<<"$(count "$1" "$2")"
  read -r -a large <<<"$(count "$1" $(($2 * 2)))"
  echo $(((large[0] - small[0]) / ($2 * $3))) $(((large[1] - small[1]) / ($2 * $3)))
}
echo "| example | fuzzylite 6 | header | of which C library | batch (per state) | fuzzylite / header |"
echo "|---|---:|---:|---:|---:|---:|"
"$binary" --benchmark_list_tests | sed -n 's|^example/\(.*\)/header$|\1|p' | grep -E "$only" | while read -r example; do
  name=$(sed 's/[.]/[.]/g' <<<"$example")
  read -r fuzzylite _ <<<"$(per "example/$name/fuzzylite" 1024 1)"
  read -r header libm <<<"$(per "example/$name/header" 4096 1)"
  read -r batch _ <<<"$(per "example/$name/batch" 4 $rows)"
  echo "| $example | $fuzzylite | $header | $libm | $batch | $(awk "BEGIN { printf \"%.1f×\", $fuzzylite / $header }") |"
done
