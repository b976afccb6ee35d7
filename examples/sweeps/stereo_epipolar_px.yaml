# Canonical sweep of stereo_epipolar_px: the stereo endoscope's calibration error, the right eye's
# rows below the left's at the image centre (facts.md: below 0.1 px ideal, about 1.3 px reported on
# an old scope; models/cell_endoscope.yaml has 0.1). Rendered (the fast mode models the D435 only),
# on the endoscope cell with its other knobs as configured; calibration errors only (every stereo
# camera method's X_WC against the truth). `rigidcal sweep --config THIS --out DIR`; the results
# are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: rendered
seed: 1
trials: 20
benchmarks: []
cell: ../../models/cell_endoscope.yaml
sources:
  stereo_epipolar_px: [0, 0.1, 0.3, 0.6, 1.0, 1.3]
