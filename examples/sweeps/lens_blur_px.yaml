# Canonical sweep of lens_blur_px: the stereo endoscope's optics, each eye's image blurred by a
# Gaussian of this sigma (px) before its colour noise (no figure is published for the da Vinci
# scopes; models/cell_endoscope.yaml has 0). Rendered (the fast mode models the D435 only), on the
# endoscope cell with its other knobs as configured; calibration errors only (every stereo camera
# method's X_WC against the truth). `rigidcal sweep --config THIS --out DIR`; the results are in
# results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: rendered
seed: 1
trials: 20
benchmarks: []
cell: ../../models/cell_endoscope.yaml
sources:
  lens_blur_px: [0, 0.5, 1, 1.5, 2]
