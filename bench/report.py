#!/usr/bin/env python3
"""Renders segway_bench's JSON (--benchmark_out) as the Markdown table in the README.

    build-native/bench/segway_bench --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
        --benchmark_out=bench.json --benchmark_out_format=json
    python3 bench/report.py bench.json

Each row is one benchmark: the time per item (a controller step, a state of a
batch, a run) and its ratio to fuzzylite's step and to the interpreter's step,
for rows that count steps. All come from the same run of the same binary; with
repetitions (interleaved at random, so a burst of load on the shared machine
spreads over all of them) each figure is the median.
"""
import json
import sys

PER_STEP = ("step/", "chain/", "batch4096/", "iteration/")
ORDER = ["step/fuzzylite", "step/interpreter", "step/evaluator", "step/header_double", "step/header_float", "step/anexo_b",
         "chain/", "iteration/", "run24s/fuzzy", "run24s/lqr_discrete", "run24s/lqr", "batch4096/scalar_loop", "batch4096/array_of_structs",
         "batch4096/struct_of_arrays", "sweep/q_m1/", "sweep/q_m1_batched/"]


def rank(name):
    """Where a benchmark goes in the table: its place in ORDER (repetitions come interleaved at random)."""
    for i, prefix in enumerate(ORDER):
        if name == prefix or (prefix.endswith("/") and name.startswith(prefix)):
            return (i, name)
    return (len(ORDER), name)


UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def per_item_ns(b):
    """The time per item; a benchmark that counts no items (hold300s/*) per iteration."""
    if "items_per_second" in b:
        return 1e9 / b["items_per_second"]
    return b["real_time"] * UNIT_NS[b.get("time_unit", "ns")]


def fmt_time(ns):
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.1f} µs"
    return f"{ns:.1f} ns"


def main(path):
    with open(path) as f:
        data = json.load(f)
    ctx = data["context"]
    medians = [b for b in data["benchmarks"] if b.get("aggregate_name") == "median"]
    runs = medians or [b for b in data["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
    for b in medians:
        b["name"] = b["run_name"]
    runs.sort(key=lambda b: rank(b["name"]))
    by_name = {b["name"]: b for b in runs}
    fuzzylite = per_item_ns(by_name["step/fuzzylite"])
    interpreter = per_item_ns(by_name["step/interpreter"])
    print(f"Machine: {ctx.get('cpu_model', '?')}, {ctx['num_cpus']} cores at {ctx['mhz_per_cpu']} MHz; "
          f"{ctx.get('compiler', '?')}, flags `{ctx.get('build_flags', '?').strip()}`; {ctx['date']}.")
    print(f"fuzzylite cross-check: {ctx.get('fuzzylite_agreement', '?')}. "
          + (f"Medians of {medians[0]['repetitions']} interleaved repetitions." if medians else "One repetition."))
    print()
    print("| benchmark | per item | items/s | × fuzzylite | × interpreter |")
    print("|---|---:|---:|---:|---:|")
    for b in runs:
        ns = per_item_ns(b)
        name = b["name"].replace("/real_time", "")
        ratios = ("", "")
        if b["name"].startswith(PER_STEP):
            ratios = (f"{fuzzylite / ns:,.0f}" if ns < fuzzylite else f"{fuzzylite / ns:.2f}",
                      f"{interpreter / ns:,.1f}")
        items = f"{b['items_per_second']:,.0f}" if "items_per_second" in b else ""
        print(f"| `{name}` | {fmt_time(ns)} | {items} | {ratios[0]} | {ratios[1]} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
