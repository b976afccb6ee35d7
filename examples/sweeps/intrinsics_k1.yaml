# Canonical sweep of intrinsics_k1: the true colour lens's radial distortion k1, which camera.yaml
# leaves out, 1 sigma (assumption: a D435 colour lens, |k1| up to about 0.05, the worst case here: at
# 0.15 the ChArUco AX = XB solutions no longer fit the motions and the plausibility gates refuse them).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  intrinsics_k1: [0, 0.01, 0.02, 0.03, 0.05]
