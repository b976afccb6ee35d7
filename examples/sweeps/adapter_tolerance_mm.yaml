# Canonical sweep of adapter_tolerance_mm: the ECM adapter's manufacturing error.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  adapter_tolerance_mm: [0, 0.1, 0.25, 0.5, 1]
