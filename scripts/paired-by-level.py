#!/usr/bin/env python3
"""Paired differences between methods at each level of a sweep, trial by trial, with 95 % t intervals.

Every trial of a sweep calibrates one simulated cell with every method, so two methods' errors on
the same trial are paired: their difference cancels what the cell's draw does to both. For each
level this prints each method's mean error and, for each other method, the mean of (method minus
the reference method) over the trials where both gave a value, with the 95 % t interval of that
mean. The rows' format is sweep/README.md's.

Usage: scripts/paired-by-level.py ROWS.csv[.gz] [--column camera.X_WC.board_points_mm]
                                   [--reference stereo_joint]
Example: scripts/paired-by-level.py results/sweeps/working_distance_m/rows.csv.gz
"""
import argparse
import csv
import gzip
import math
import statistics

# Two-sided 95 % quantiles of Student's t for 1..30 degrees of freedom; 1.96 beyond.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
       2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
       2.052, 2.048, 2.045, 2.042]


def t95(dof):
    return T95[dof - 1] if dof <= len(T95) else 1.96


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("rows")
    parser.add_argument("--column", default="camera.X_WC.board_points_mm")
    parser.add_argument("--reference", default="stereo_joint")
    args = parser.parse_args()
    opener = gzip.open if args.rows.endswith(".gz") else open
    with opener(args.rows, "rt", newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or args.column not in rows[0]:
        raise SystemExit(f"{args.rows}: no column {args.column}")
    source = rows[0]["source"]
    levels, methods, value = [], [], {}
    for r in rows:
        if r["method"] == "-":  # a trial whose cell failed
            continue
        if r["level"] not in levels:
            levels.append(r["level"])
        if r["method"] not in methods:
            methods.append(r["method"])
        v = number(r[args.column])
        if not math.isnan(v):
            value[(r["level"], r["method"], r["trial"])] = v
    methods = [m for m in methods if any((l, m, t) in value for (l, _, t) in value)]
    if args.reference not in methods:
        raise SystemExit(f"{args.rows}: no method {args.reference} has a value in {args.column}")
    print(f"{source}: {args.column}, mm; paired differences from {args.reference} "
          "(mean [95 % t interval], n trials)\n")
    print("| level | method | mean (n) | minus " + args.reference + " |")
    print("|---|---|---|---|")
    for level in levels:
        trials = sorted({t for (l, _, t) in value if l == level}, key=int)
        for m in methods:
            own = [value[(level, m, t)] for t in trials if (level, m, t) in value]
            if not own:
                continue
            text = f"| {level} | {m} | {statistics.mean(own):.3f} ({len(own)}) | "
            if m != args.reference:
                d = [value[(level, m, t)] - value[(level, args.reference, t)] for t in trials
                     if (level, m, t) in value and (level, args.reference, t) in value]
                if len(d) >= 2:
                    half = t95(len(d) - 1) * statistics.stdev(d) / math.sqrt(len(d))
                    mean = statistics.mean(d)
                    text += f"{mean:+.3f} [{mean - half:+.3f}, {mean + half:+.3f}] ({len(d)})"
            print(text + " |")


if __name__ == "__main__":
    main()
