# Canonical sweep of color_depth_extrinsic_deg: the factory depth-to-colour extrinsic's rotation
# error, 1 sigma per axis (no figure published: 0.1 deg the stated assumption, 1 deg a worst case).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  color_depth_extrinsic_deg: [0, 0.05, 0.1, 0.3, 1]
