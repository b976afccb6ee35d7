# Canonical sweep of servo_repeatability_mm: where a servoed move truly leaves the tip, 1 sigma
# per axis per move. The default 0.1 mm is facts.md's floor between repeated reaches ("dVRK
# accuracy"); 0.5 mm a worn or badly tuned arm.
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  servo_repeatability_mm: [0, 0.05, 0.1, 0.2, 0.5]
