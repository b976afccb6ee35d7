# Canonical sweep of joint_noise_rad: per-reading noise of the revolute joints (one encoder count is 7.7e-6 rad).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  joint_noise_rad: [0, 7.7e-06, 3e-05, 0.0001, 0.0003]
