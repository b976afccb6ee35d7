# Canonical sweep of intrinsics_focal_px: the true colour camera's fx, fy off camera.yaml's, 1 sigma
# each (assumption: 5 px, about 0.5 % of 920 px; 10 px, about 1 %, the worst case: at 20 px the
# AX = XB solutions no longer fit the motions and the plausibility gates refuse them, as they should).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  intrinsics_focal_px: [0, 2, 5, 10]
