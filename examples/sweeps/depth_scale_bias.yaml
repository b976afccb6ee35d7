# Canonical sweep of depth_scale_bias: the D435's depth scale error. The default -0.2 % is a tared
# unit; -0.7 % an untared one at the cell's range if its error is a disparity offset (-1.93 % at 1 m
# scaled by Z^2); -1.93 % the out-of-box unit at 1 m taken at face value, the worst case
# (models/untared_d435.yaml); facts.md, "RealSense D435".
# The other knobs keep models/cell.yaml's values. `rigidcal sweep --config THIS --out DIR`;
# the results are in results/sweeps/ (scripts/canonical-results.sh). Format: sweep/README.md.
sensor: analytic
seed: 1
trials: 100
benchmarks: [grasping]
quick_benchmarks: true
sources:
  depth_scale_bias: [-0.04, -0.0193, -0.01, -0.007, -0.002, 0, 0.02]
