# Canonical sweep of depth_subpixel: the D435's subpixel disparity noise (Intel: 0.03 to 0.1).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  depth_subpixel: [0, 0.03, 0.08, 0.15, 0.3]
