# Canonical sweep of hysteresis_touch_mm: the backlash of the clutched touches (the encoders
# dragged behind the joints the hand moves), as tip mm at a 0.1 m lever. The default 0.3 is a stated
# assumption; the worst case 3 mm is Hwang et al.'s 2.96 mm uncompensated tracking error taken as a
# static lag (facts.md, "dVRK accuracy").
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  hysteresis_touch_mm: [0, 0.1, 0.3, 0.5, 1, 2, 3]
