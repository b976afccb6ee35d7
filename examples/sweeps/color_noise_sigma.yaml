# Canonical sweep of color_noise_sigma: colour noise, 8-bit levels.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  color_noise_sigma: [0, 1, 2, 4, 8]
