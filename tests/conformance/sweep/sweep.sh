#!/usr/bin/env bash
# Beyond the tests: COUNT made-up engines of SEED (make_engines with the rare draws: every
# FLL feature fuzzc compiles, outputs declared before the inputs that name them, and names
# shared by an input and an output, which must be refused), each compiled by fuzzc into a
# header and held to fuzzylite 6 on 3000 points (driver.cpp), which the conformance tests'
# 16 engines cannot cover. Prints one line per
# engine and, at the end, how many failed to compile or differ; exits 1 if any did.
#   tests/conformance/sweep/sweep.sh SEED COUNT [BUILD_DIR] [CXX]   (after a build; default build, c++)
# CXXFLAGS, if set, is added to each header's compile (for instance -march=native, for the
# batch in the machine's widest vectors; with -ffp-contract=off, as the header asks wherever
# FMA is on).
set -euo pipefail
seed=$1
count=$2
build=${3:-build}
cxx=${4:-c++}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
refused=0
for ((k = 0; k < count; k++)); do
  fll=$work/made_${seed}_$k.fll
  "$build/tests/conformance/make_engines" "$fll" "$k" "$seed" rare
  if head -1 "$fll" | grep -q '^# in0 names an input and an output'; then
    # Refused at the output's name, pointing at the input's: anything else is a failure.
    if "$build/dsl/fuzzc/fuzzc" compile "$fll" -o "$work/e.hpp" 2>"$work/err" ||
      ! grep -q "made_${seed}_$k.fll:[0-9]*:1[67]: error: a variable named 'in0' is already declared" "$work/err" ||
      ! grep -q "note: first declared here" "$work/err"; then
      echo "engine $k of seed $seed: a name shared by an input and an output was not refused as it should be: $(head -3 "$work/err")"
      cp "$fll" .
      failed=$((failed + 1))
    fi
    refused=$((refused + 1))
    continue
  fi
  if ! "$build/dsl/fuzzc/fuzzc" compile "$fll" --namespace sweep -o "$work/e.hpp" 2>"$work/err"; then
    echo "engine $k of seed $seed: fuzzc compile failed: $(head -3 "$work/err")"
    cp "$fll" .
    failed=$((failed + 1))
    continue
  fi
  # shellcheck disable=SC2086 # CXXFLAGS is a list of flags
  if ! "$cxx" -std=c++17 -O2 ${CXXFLAGS:-} -DFUZZC_HEADER="\"$work/e.hpp\"" "$here/driver.cpp" -o "$work/driver" -lfuzzylite 2>"$work/err"; then
    echo "engine $k of seed $seed: its header does not compile: $(grep -m3 error "$work/err")"
    cp "$fll" .
    failed=$((failed + 1))
    continue
  fi
  if ! "$work/driver" "$fll" $((seed + k)); then
    cp "$fll" .
    failed=$((failed + 1))
  fi
done
echo "seed $seed: $failed of $count engines failed (each failing engine's .fll copied here); $refused named an input's variable again and were refused"
[ "$failed" -eq 0 ]
