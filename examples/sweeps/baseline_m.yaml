# Canonical sweep of baseline_m: the stereo endoscope's baseline (a parameter of the cell, not a
# noise source: sweep/cell_parameters.h). facts.md: the Xi's scope 4.14-4.36 mm (SCARED), no
# published figure for the Classic or Si scopes, simulators use 4 and 6 mm; models/cell_endoscope.yaml
# has 4.3 mm. The stereo methods' depth is Z^2 sigma_d / (f B): the triangulating ones should gain
# with B, the left eye alone not at all. Rendered, the endoscope cell's noise as configured;
# calibration errors only. `rigidcal sweep --config THIS --out DIR`; the results are in
# results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: rendered
seed: 1
trials: 20
benchmarks: []
cell: ../../models/cell_endoscope.yaml
sources:
  baseline_m: [0.003, 0.004, 0.0043, 0.005, 0.006]
