#!/usr/bin/env python3
"""Prints the tables of results/sweeps/README.md from the canonical sweeps' rows.

For each sweep folder results/sweeps/KNOB (rows.csv.gz, sweep.yaml): the mean over the trials at the
lowest and the highest level of the knob, for the D435 cell's sweeps the quick grasping benchmark
and the camera on the ECM tip (X_KC, board points) of rigidcal, tsai and refined_charuco, for the
stereo endoscope's the camera registration (X_WC, board points) of each stereo camera method; and
the trials whose cell failed. The format of the rows is sweep/README.md's.

Usage: scripts/sweep-index.py [results/sweeps]   (run by scripts/canonical-results.sh)
"""
import csv
import gzip
import math
import pathlib
import sys

D435_METHODS = ["rigidcal", "tsai", "refined_charuco"]
# The stereo cell's default camera method, stereo_aruco, is its rows' `rigidcal` method.
STEREO_METHODS = ["rigidcal", "stereo_joint", "stereo_left", "stereo_sgbm"]


def number(text):
    try:
        value = float(text)
    except ValueError:
        return math.nan
    return value


def mean(values):
    values = [v for v in values if not math.isnan(v)]
    return sum(values) / len(values) if values else math.nan


def cell(value):
    return "-" if math.isnan(value) else f"{value:.2f}"


def level_text(value):
    return f"{value:g}"


def read(folder):
    """The rows, the sensor mode, the levels in the sweep's order (the `level` column is the knob's
    value), the values by (level, method, column), the trials and the failed ones."""
    with gzip.open(folder / "rows.csv.gz", "rt", newline="") as f:
        rows = list(csv.DictReader(f))
    sensor = rows[0]["sensor"] if rows else "?"
    levels = []
    values = {}
    trials, failed = set(), set()
    for r in sorted(rows, key=lambda r: int(r["trial_index"])):
        if r["level"] not in levels:
            levels.append(r["level"])
        trials.add(r["trial_index"])
        if r["method"] == "-":
            failed.add(r["trial_index"])
            continue
        for column in ("grasping.mean_mm", "hand_eye.X_KC.board_points_mm",
                       "camera.X_WC.board_points_mm"):
            values.setdefault((r["level"], r["method"], column), []).append(number(r.get(column, "")))
    return rows, sensor, levels, values, len(trials), len(failed)


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "results/sweeps")
    d435, stereo = [], []
    for folder in sorted(p for p in root.iterdir() if (p / "rows.csv.gz").exists()):
        knob = folder.name
        rows, sensor, levels, values, trials, failed = read(folder)
        low, high = levels[0], levels[-1]
        shown = ", ".join(level_text(number(level)) for level in levels)

        def span(method, column):
            a = mean(values.get((low, method, column), []))
            b = mean(values.get((high, method, column), []))
            return f"{cell(a)} → {cell(b)}"

        is_stereo = any(r["method"] == "stereo_joint" for r in rows)
        if is_stereo:
            cells = [span(m, "camera.X_WC.board_points_mm") for m in STEREO_METHODS]
            stereo.append(f"| `{knob}` | {sensor} | {shown} | " + " | ".join(cells) +
                          f" | {failed} of {trials} |")
        else:
            cells = [span(m, "grasping.mean_mm") for m in D435_METHODS]
            cells += [span(m, "hand_eye.X_KC.board_points_mm") for m in D435_METHODS]
            d435.append(f"| `{knob}` | {sensor} | {shown} | " + " | ".join(cells) +
                        f" | {failed} of {trials} | [report]({knob}/plots/report.md), "
                        f"[figure]({knob}/plots/{knob}.png) |")
    print("| knob | mode | levels | grasping, rigidcal | grasping, tsai | grasping, refined_charuco "
          "| X_KC, rigidcal | X_KC, tsai | X_KC, refined_charuco | failed cells | report |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    print("\n".join(d435))
    print()
    print("| knob | mode | levels | `stereo_aruco` (rigidcal) | `stereo_joint` | `stereo_left` | "
          "`stereo_sgbm` | failed cells |")
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(stereo))


if __name__ == "__main__":
    main()
