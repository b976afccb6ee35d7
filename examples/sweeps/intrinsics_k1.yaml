# Canonical sweep of intrinsics_k1: the true colour lens's radial distortion k1, which camera.yaml
# leaves out, 1 sigma (assumption: a D435 colour lens, |k1| up to about 0.05; 0.15 a worst case).
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  intrinsics_k1: [0, 0.01, 0.03, 0.05, 0.15]
