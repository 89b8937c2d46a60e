#!/usr/bin/env python3
"""Writes tests/golden/segway_points.csv: inputs for the golden map outputs.

Deterministic (a fixed seed, Python's own Mersenne Twister): each input swept
through its breakpoints with the others at rest, a coarse grid of all five, and
random points out to 1e6 times each limit. Run from the repository root:

    python3 tests/golden/make_points.py > tests/golden/segway_points.csv
"""
import itertools
import random

NAMES = ["phi3", "phi3_dot", "vel_right", "vel_left", "curv"]
LIMITS = [0.011, 0.08, 0.9, 0.9, 0.3]


def probes(limit):
    d = limit * 1e-9
    return [-10 * limit, -limit - d, -limit, -limit + d, -limit / 2, -d, 0.0, d, limit / 2, limit - d, limit, limit + d, 10 * limit]


rows = []
for i, limit in enumerate(LIMITS):
    for v in probes(limit):
        row = [0.0] * 5
        row[i] = v
        rows.append(row)
coarse = [[-l, -l / 3, 0.0, l / 2, 2 * l] for l in LIMITS]
rows.extend(list(r) for r in itertools.product(*coarse))
rng = random.Random(2011)
for _ in range(1000):
    row = []
    for limit in LIMITS:
        u = rng.uniform(-3, 3) if rng.random() < 0.8 else rng.choice([-1, 1]) * 10 ** rng.uniform(-3, 6)
        row.append(u * limit)
    rows.append(row)

print(",".join(NAMES))
for row in rows:
    print(",".join(repr(v) for v in row))
