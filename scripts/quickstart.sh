#!/usr/bin/env bash
# README's first command: installs and builds what is missing (scripts/setup.sh), then runs the main
# job on the built-in simulator: simulate the dVRK cell (MuJoCo, rendered RGB-D), calibrate it from
# the touches and the rendered images with every method, evaluate each estimate against the
# simulator's ground truth, and run the four benchmarks of the paper for every method (rigidcal
# bench: tables, figures, report.md). Everything goes to results/quickstart/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
rigidcal=build/cli/rigidcal
out=results/quickstart
mkdir -p "$out"
"$rigidcal" simulate --out "$out/dataset" --seed 7
"$rigidcal" calibrate "$out/dataset" -o "$out/calibration.yaml"
"$rigidcal" evaluate "$out/calibration.yaml" --truth "$out/dataset/truth.yaml" --json "$out/evaluation.json"
"$rigidcal" bench --out "$out/bench" --seed 7
