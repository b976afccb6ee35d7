# Canonical sweep of hysteresis_reach_mm: the backlash of the servoed reaches (the joints
# trailing the motors servoed onto the goal), as tip mm at a 0.1 m lever. The default 0.5 is a stated
# assumption; the worst case 2 mm is two thirds of Hwang et al.'s 2.96 mm uncompensated tracking
# error taken as a static lag (facts.md, "dVRK accuracy"). At 3 mm the ECM's servoed poses (30 mrad
# per joint) bring the AX = XB rotation residual to 0.91 of its plausibility bound in 8 trials per
# level (tests/plausibility_sweeps_test), so 100 trials would fire the gate.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  hysteresis_reach_mm: [0, 0.1, 0.3, 0.5, 1, 2]
