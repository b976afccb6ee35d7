# Canonical sweep of touch_placement_mm: the operator's placement of a tip on a dot.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  touch_placement_mm: [0, 0.25, 0.5, 1, 2]
