# Canonical sweep of joint_noise_m: per-reading noise of the insertion joint (one encoder count is 1.3e-6 m).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  joint_noise_m: [0, 1.3e-06, 1e-05, 5e-05, 0.0002]
