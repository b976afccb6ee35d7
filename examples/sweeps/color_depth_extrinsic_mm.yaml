# Canonical sweep of color_depth_extrinsic_mm: the factory depth-to-colour extrinsic's translation
# error, 1 sigma per axis (facts.md: it has its own factory error, no figure published; 0.5 mm the
# stated assumption of models/cell.yaml, 3 mm a worst case).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  color_depth_extrinsic_mm: [0, 0.25, 0.5, 1, 3]
