# Canonical sweep of depth_drift_mm: a depth offset drawn per capture (thermal drift between
# captures; no figure published: 0.3 mm the stated assumption of models/cell.yaml, 2 mm a worst
# case).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  depth_drift_mm: [0, 0.1, 0.3, 1, 2]
