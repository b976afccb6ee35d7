# Canonical sweep of working_distance_m: the stereo endoscope's distance from the board at the
# calibration capture (a parameter of the cell, not a noise source: sweep/cell_parameters.h), set
# by the ECM's insertion, every capture moved along the shaft alike. facts.md: labs calibrate at
# 100-200 mm; models/cell_endoscope.yaml has 119.3 mm. Which stereo camera method to use at which
# distance (README, "The stereo endoscope"). Rendered (the fast mode models the D435 only), the
# endoscope cell's noise as configured, the board and marker as configured (the 15 mm marker is
# 78 px wide at 200 mm); calibration errors only. `rigidcal sweep --config THIS --out DIR`; the
# results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: rendered
seed: 1
trials: 20
benchmarks: []
cell: ../../models/cell_endoscope.yaml
sources:
  working_distance_m: [0.06, 0.08, 0.1, 0.12, 0.15, 0.2]
