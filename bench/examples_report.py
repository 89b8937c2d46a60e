#!/usr/bin/env python3
"""Renders examples_bench's JSON (--benchmark_out) as the README's table: per
fuzzylite example, the time of one evaluation by fuzzylite 6, fuzzc's
interpreter, its in-process evaluator of the flat IR, the generated header one
evaluation at a time, and the header's batch form (time per state), with the
header's and the batch's speed-ups over fuzzylite, and the time an example's
C library calls take timed alone, beside its header's (which overlaps them with
its other work, so the two do not subtract). Every figure comes from the same run of the same binary; with repetitions (interleaved at random) each is
the median.

    build/bench/examples_bench --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \\
        --benchmark_out=examples.json --benchmark_out_format=json
    python3 bench/examples_report.py examples.json
"""
import json
import statistics
import sys

COLUMNS = ["fuzzylite", "interpreter", "evaluator", "header", "batch"]


def fmt_time(ns):
    return f"{ns / 1e3:.2f} µs" if ns >= 1e3 else f"{ns:.1f} ns" if ns < 10 else f"{ns:.0f} ns"


def main(path):
    with open(path) as f:
        run = json.load(f)
    times, libm = {}, {}
    for b in run["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        kind, example, who = b["name"].split("/")[:3]
        if kind == "libm":
            libm.setdefault(example, {}).setdefault(who, []).append(1e9 / b["items_per_second"])
            continue
        times.setdefault(example, {}).setdefault(who, []).append(1e9 / b["items_per_second"])
    ctx = run["context"]
    print(f"{ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs at {ctx.get('mhz_per_cpu', '?')} MHz, "
          f"{len(next(iter(times.values()))['fuzzylite'])} repetitions, medians\n")
    print("| example | fuzzylite 6 | interpreter | IR evaluator | header | batch (per state) | × fuzzylite: header | batch |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    header_ratios, batch_ratios = [], []
    for example in sorted(times):
        m = {who: statistics.median(times[example][who]) for who in COLUMNS}
        header_ratios.append(m["fuzzylite"] / m["header"])
        batch_ratios.append(m["fuzzylite"] / m["batch"])
        cells = " | ".join(fmt_time(m[who]) for who in COLUMNS)
        print(f"| {example} | {cells} | {header_ratios[-1]:.1f}× | {batch_ratios[-1]:.1f}× |")
    print(f"\nheader: slowest {min(header_ratios):.1f}×, median {statistics.median(header_ratios):.1f}× fuzzylite; "
          f"batch: slowest {min(batch_ratios):.1f}×, median {statistics.median(batch_ratios):.1f}×")
    for example, functions in sorted(libm.items()):
        calls = {name: statistics.median(runs) for name, runs in sorted(functions.items())}
        alone = ", ".join(f"{name} {fmt_time(t)}" for name, t in calls.items())
        m = {who: statistics.median(times[example][who]) for who in ("fuzzylite", "header")}
        print(f"{example}: its C library calls, timed alone: {alone} ({fmt_time(sum(calls.values()))} in all); "
              f"its header {fmt_time(m['header'])}; fuzzylite / 20 = {fmt_time(m['fuzzylite'] / 20)}")


if __name__ == "__main__":
    main(sys.argv[1])
