# Canonical sweep of depth_ripple_mm: the D435's spatially correlated depth error field (RMS,
# fixed per unit, correlation length depth_ripple_length_px = 200 px; sim/camera_error.h). facts.md
# says real depth noise is spatially correlated and gives no figure: 0.5 mm is the stated assumption
# of models/cell.yaml, 2 mm a worst case (about the 2 % absolute accuracy bound scaled to 0.37 m).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  depth_ripple_mm: [0, 0.25, 0.5, 1, 2]
