# Canonical sweep of kinematic_error_mean_mm: the true arm's kinematic error (facts.md: 1.02 mm mean).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  kinematic_error_mean_mm: [0, 0.5, 1.02, 2, 4]
