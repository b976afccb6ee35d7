#!/usr/bin/env bash
# README's first command: installs and builds what is missing (scripts/setup.sh), then runs the main
# job: calibrate a dataset with every method and evaluate the result against its ground truth.
# Results go to results/quickstart/ (calibration.yaml, evaluation.json).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
rigidcal=build/cli/rigidcal
out=results/quickstart
mkdir -p "$out"
"$rigidcal" calibrate examples/synthetic -o "$out/calibration.yaml"
"$rigidcal" evaluate "$out/calibration.yaml" --truth examples/synthetic/truth.yaml --json "$out/evaluation.json"
