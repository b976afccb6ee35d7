#!/usr/bin/env bash
# Regenerates the canonical results committed under results/ (README.md shows them):
#   results/calibration/  simulate (seed 7, models/cell.yaml) -> calibrate -> evaluate
#   results/bench/        rigidcal bench --seed 7 (the four benchmarks; docs/benchmarks.md)
# Run after scripts/setup.sh. The simulated dataset itself (images) is not committed: the seed and
# the configuration in each result's meta data regenerate it byte for byte.
set -euo pipefail
cd "$(dirname "$0")/.."
rigidcal=build/cli/rigidcal
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$rigidcal" simulate --out "$work/dataset" --seed 7
mkdir -p results/calibration
"$rigidcal" calibrate "$work/dataset" -o results/calibration/calibration.yaml \
  --report results/calibration/calibration_report.png
"$rigidcal" evaluate results/calibration/calibration.yaml --truth "$work/dataset/truth.yaml" \
  --json results/calibration/evaluation.json | grep -v '^wrote' > results/calibration/evaluation.txt
"$rigidcal" bench --out results/bench --seed 7
