# Canonical sweep of hysteresis_touch_mm: the backlash of the clutched touches (the encoders
# dragged behind the joints the hand moves), as tip mm at a 0.1 m lever. The default 0.3 is a stated
# assumption; the worst case 2 mm is two thirds of Hwang et al.'s 2.96 mm uncompensated tracking
# error taken as a static lag (facts.md, "dVRK accuracy"). At 3 mm the ECM's touches (its adapter
# tip 0.25 m from its RCM: 7.5 mm per joint) no longer fit the board's layout and the plausibility
# gate refuses them (docs/plausibility.md), as a lab would see at the board.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  hysteresis_touch_mm: [0, 0.1, 0.3, 0.5, 1, 2]
