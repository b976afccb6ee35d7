# Canonical sweep of depth_edge_window_px: the stereo matching window's foreground fattening at
# depth steps (facts.md: the window spans about 4 mm at 0.37 m, 10 colour pixels at 920 px; 20 px
# a worst case). depth_edge_jump_mm's invalidation keeps its default.
# Rendered mode: this knob acts on the depth image's edges, which the fast mode's analytic sensor
# model does not model (docs/fast-mode.md).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: rendered
seed: 1
trials: 4
benchmarks: []
quick_benchmarks: true
sources:
  depth_edge_window_px: [0, 4, 10, 20]
