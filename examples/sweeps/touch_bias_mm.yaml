# Canonical sweep of touch_bias_mm: a person's touch landing past the dot along the direction the
# tip moved in. The default 0.3 mm and the 0.2-0.5 mm range are a stated assumption (no published
# figure); 1 mm a careless operator.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  touch_bias_mm: [0, 0.1, 0.2, 0.3, 0.5, 1]
