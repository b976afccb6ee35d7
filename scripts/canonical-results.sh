#!/usr/bin/env bash
# Regenerates the canonical results committed under results/ (README.md shows them):
#   results/calibration/  simulate (seed 7, models/cell.yaml) -> calibrate -> evaluate
#   results/bench/        rigidcal bench --seed 7 (the four benchmarks; docs/benchmarks.md)
#   results/bench-seeds/  rigidcal bench --seeds 20 (every figure over 20 cells, with intervals and
#                         paired differences); its per-trial CSVs (40 MB) are not kept
#   results/bench-stereo-seeds/  the same on models/cell_endoscope.yaml (the stereo endoscope),
#                         seeds 1..10, quick sizes (README, "The stereo endoscope")
#   results/sweeps/KNOB/  rigidcal sweep --config examples/sweeps/KNOB.yaml, one per noise knob
#                         (and the cell parameters working_distance_m, baseline_m)
#                         (sweep/README.md); `--no-sweeps` skips them, `--only-sweeps` runs only them
#   results/budget/       rigidcal budget --seeds 20 on models/cell.yaml (every error source on
#                         at its default: which one limits each method, fast
#                         mode; budget/README.md); `--only-budget` runs only it and the next
#   results/budget-rendered/  the same for the sources only the rendered mode models (the depth
#                         image's grazing margin, edge jumps and the matching window's edge
#                         fattening), rendered, 5 seeds
# Run after scripts/setup.sh. The simulated dataset itself (images) is not committed: the seed and
# the configuration in each result's meta data regenerate it byte for byte.
set -euo pipefail
cd "$(dirname "$0")/.."
rigidcal=build/cli/rigidcal
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sweeps=yes main=yes budget=yes
[ "${1:-}" = "--no-sweeps" ] && sweeps=no
[ "${1:-}" = "--only-sweeps" ] && main=no budget=no
[ "${1:-}" = "--only-budget" ] && main=no sweeps=no
if [ $main = yes ]; then
"$rigidcal" simulate --out "$work/dataset" --seed 7
mkdir -p results/calibration
"$rigidcal" calibrate "$work/dataset" -o results/calibration/calibration.yaml \
  --report results/calibration/calibration_report.png
"$rigidcal" evaluate results/calibration/calibration.yaml --truth "$work/dataset/truth.yaml" \
  --json results/calibration/evaluation.json | grep -v '^wrote' > results/calibration/evaluation.txt
# A fresh folder, as for the sweeps: the canonical result is one run of this revision.
rm -rf results/bench
"$rigidcal" bench --out results/bench --seed 7
"$rigidcal" bench --out "$work/bench-seeds" --seeds 20 --threads 2
# Everything but the folder's own README.md is regenerated.
find results/bench-seeds -mindepth 1 ! -name README.md -delete 2>/dev/null || true
mkdir -p results/bench-seeds
for f in summary.json report.md per_seed.csv calibration_errors.csv calibration.yaml; do
  cp "$work/bench-seeds/$f" results/bench-seeds/
done
cp "$work/bench-seeds/"*.png results/bench-seeds/
"$rigidcal" bench --config models/cell_endoscope.yaml --out "$work/bench-stereo-seeds" --seeds 10 \
  --quick
find results/bench-stereo-seeds -mindepth 1 ! -name README.md -delete 2>/dev/null || true
mkdir -p results/bench-stereo-seeds
for f in summary.json report.md per_seed.csv calibration_errors.csv calibration.yaml; do
  cp "$work/bench-stereo-seeds/$f" results/bench-stereo-seeds/
done
cp "$work/bench-stereo-seeds/"*.png results/bench-stereo-seeds/
fi
if [ $sweeps = yes ]; then
  for config in examples/sweeps/*.yaml; do
    knob=$(basename "$config" .yaml)
    # A fresh folder: a canonical result is one uninterrupted run of this revision.
    rm -rf "results/sweeps/$knob"
    "$rigidcal" sweep --config "$config" --out "results/sweeps/$knob"
    # The table compressed (3.4 MB -> 0.5 MB for 500 trials); `gunzip -k` it to re-plot or merge.
    gzip -9 -n -f "results/sweeps/$knob/rows.csv"
  done
fi
if [ $budget = yes ]; then
  rm -rf results/budget
  "$rigidcal" budget --config models/cell.yaml --seeds 20 --threads 2 --out results/budget
  # Every trial's rows compressed; `gunzip -k` it to read them.
  gzip -9 -n -f results/budget/trials.csv
  sed -i 's/^trials.csv$/trials.csv.gz/' results/budget/.rigidcal-output
  rm -rf results/budget-rendered
  "$rigidcal" budget --config models/cell.yaml --sensor rendered --seeds 5 --threads 2 \
    --sources grazing_margin_deg depth_edge_jump_mm depth_edge_window_px --out results/budget-rendered
  gzip -9 -n -f results/budget-rendered/trials.csv
  sed -i 's/^trials.csv$/trials.csv.gz/' results/budget-rendered/.rigidcal-output
fi
