# Canonical sweep of base_rotation_jitter_deg: the setup joints' rotation of the bases off their design.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  base_rotation_jitter_deg: [0, 0.5, 1, 2, 4]
