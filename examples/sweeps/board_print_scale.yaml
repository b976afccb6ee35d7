# Canonical sweep of board_print_scale: the printed board's relative scale error (its dots and
# marker (1 + s) times the nominal geometry the calibration uses). The default +0.1 % is a stated
# assumption for a laser print; +-1 % an office printer's fit-to-page, the worst case.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  board_print_scale: [-0.01, -0.003, -0.001, 0, 0.001, 0.003, 0.01]
