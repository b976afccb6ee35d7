# Canonical sweep of depth_scale_bias: the D435's depth scale error (an out-of-box unit: -1.93 %).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  depth_scale_bias: [-0.04, -0.0193, -0.01, 0, 0.02]
