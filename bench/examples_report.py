#!/usr/bin/env python3
"""Renders examples_bench's JSON (--benchmark_out) as the README's table: per
fuzzylite example, the time of one evaluation by fuzzylite 6 and by fuzzc's
interpreter, and their ratio. Every figure comes from the same run of the same
binary; with repetitions (interleaved at random) each is the median.

    build/bench/examples_bench --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \\
        --benchmark_out=examples.json --benchmark_out_format=json
    python3 bench/examples_report.py examples.json
"""
import json
import statistics
import sys


def fmt_time(ns):
    return f"{ns / 1e3:.2f} µs" if ns >= 1e3 else f"{ns:.0f} ns"


def main(path):
    with open(path) as f:
        run = json.load(f)
    times = {}
    for b in run["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        _, example, who = b["name"].split("/")[:3]
        times.setdefault(example, {}).setdefault(who, []).append(1e9 / b["items_per_second"])
    ctx = run["context"]
    print(f"{ctx.get('host_name', '?')}, {ctx.get('num_cpus', '?')} CPUs at {ctx.get('mhz_per_cpu', '?')} MHz, "
          f"{len(next(iter(times.values()))['fuzzylite'])} repetitions, medians\n")
    print("| example | fuzzylite 6 | fuzzc interpreter | fuzzylite / interpreter |")
    print("|---|---:|---:|---:|")
    ratios = []
    for example in sorted(times):
        fl = statistics.median(times[example]["fuzzylite"])
        ours = statistics.median(times[example]["interpreter"])
        ratios.append(fl / ours)
        print(f"| {example} | {fmt_time(fl)} | {fmt_time(ours)} | {fl / ours:.2f}× |")
    print(f"\nslowest ratio {min(ratios):.2f}×, median {statistics.median(ratios):.2f}×")


if __name__ == "__main__":
    main(sys.argv[1])
