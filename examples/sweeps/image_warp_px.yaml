# Canonical sweep of image_warp_px: the stereo endoscope's eyes displaced by a smooth random field
# (sim/stereo_camera.h), the stand-in for what puts a real camera's marker corners 0.05-0.1 px off
# (facts.md) where the rendered ones are about 0.002 px off; the corner error each level makes is
# 0.6-0.8 of it (sim/test/stereo_camera_test.cc). models/cell_endoscope.yaml has 0.1. Which stereo
# camera method holds up when the corners are a real camera's (README, "The stereo endoscope").
# Rendered (the fast mode models the D435 only), the endoscope cell's other knobs as configured;
# calibration errors only. `rigidcal sweep --config THIS --out DIR`; the results are in
# results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: rendered
seed: 1
trials: 20
benchmarks: []
cell: ../../models/cell_endoscope.yaml
sources:
  image_warp_px: [0, 0.05, 0.1, 0.15, 0.2, 0.3]
