# Canonical sweep of intrinsics_focal_px: the true colour camera's fx, fy off camera.yaml's, 1 sigma
# each (assumption: 5 px, about 0.5 % of 920 px; 20 px, about 2 %, a worst case).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  intrinsics_focal_px: [0, 2, 5, 10, 20]
