# Canonical sweep of intrinsics_principal_px: the true colour camera's cx, cy off camera.yaml's, 1
# sigma each (assumption: 3 px; 15 px a worst case).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  intrinsics_principal_px: [0, 1, 3, 8, 15]
