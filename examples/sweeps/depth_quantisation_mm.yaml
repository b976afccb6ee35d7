# Canonical sweep of depth_quantisation_mm: the depth stream's step (16UC1 millimetres: 1).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  depth_quantisation_mm: [0, 0.5, 1, 2, 4]
