# Canonical sweep of base_position_jitter_mm: the setup joints' placement of the RCMs off their design.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  base_position_jitter_mm: [0, 5, 10, 15, 20]
