# Canonical sweep of depth_edge_jump_mm: depth invalid at depth edges.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
# Rendered mode: this knob acts on the depth image's validity masks, which the fast mode's
# analytic sensor model does not model (docs/fast-mode.md).
sensor: rendered
seed: 1
trials: 4
benchmarks: []
quick_benchmarks: true
sources:
  depth_edge_jump_mm: [0, 2, 5, 10, 20]
