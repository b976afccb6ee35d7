#!/usr/bin/env bash
# The stereo endoscope's camera registrations side by side over seeds: for each seed,
# `rigidcal simulate --config models/cell_endoscope.yaml`, `calibrate` and `evaluate` with
# build/cli/rigidcal; then each method's RMS error at the board points (evaluate's board_mm of the
# camera.X_WC rows) and the paired difference of every other method from the reference method, its
# mean and 95 % interval (Student's t over the seeds). Until the stereo sweeps exist, this is how
# README's comparison of the stereo methods was measured (seeds 1-20).
#
#   scripts/compare-stereo-methods.sh [FIRST_SEED LAST_SEED [REFERENCE]]   default 1 20 stereo_joint
#
# CONFIG=FILE compares on another stereo cell (default models/cell_endoscope.yaml), e.g. one whose
# colour noise is a sweep level.
set -euo pipefail
cd "$(dirname "$0")/.."
rigidcal=build/cli/rigidcal
first=${1:-1}
last=${2:-20}
reference=${3:-stereo_joint}
config=${CONFIG:-models/cell_endoscope.yaml}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for seed in $(seq "$first" "$last"); do
  "$rigidcal" simulate --config "$config" --out "$work/dataset" --seed "$seed" \
    > /dev/null
  "$rigidcal" calibrate "$work/dataset" -o "$work/calibration.yaml" -q
  "$rigidcal" evaluate "$work/calibration.yaml" --truth "$work/dataset/truth.yaml" |
    awk -v seed="$seed" '$1 == "camera.X_WC" && $2 ~ /^stereo_/ && $3 != "unusable" { print seed, $2, $5 }'
  rm -rf "$work/dataset" "$work/calibration.yaml"
done | awk -v reference="$reference" '
  # A method that refused a seed (stereo_left on a nearly face-on view) has no row for it: its
  # figures are over the seeds it measured, each pair over the seeds both measured.
  { error[$1, $2] = $3; seeds[$1] = 1; methods[$2] = 1 }
  function quantile(dof) {  # Student t quantile 0.975, table to 30, then 1.96
    return (dof <= 30) ? t[dof] : 1.96
  }
  END {
    split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228 2.201 2.179 2.160 2.145 " \
          "2.131 2.120 2.110 2.101 2.093 2.086 2.080 2.074 2.069 2.064 2.060 2.056 2.052 2.048 " \
          "2.045 2.042", t, " ")
    n = 0; for (s in seeds) n++
    printf "%d seeds: RMS error at the board points (mm)\n", n
    for (m in methods) {
      sum = 0; k = 0
      for (s in seeds) if ((s, m) in error) { sum += error[s, m] ^ 2; k++ }
      printf "  %-14s %.3f%s\n", m, sqrt(sum / k), (k < n) ? sprintf(" (%d seeds)", k) : ""
    }
    if (!(reference in methods)) { print "no method " reference " in the evaluations"; exit 1 }
    printf "paired difference from %s (mm): mean [95 %% interval]\n", reference
    for (m in methods) {
      if (m == reference) continue
      mean = 0; k = 0
      for (s in seeds) if (((s, m) in error) && ((s, reference) in error)) {
        mean += error[s, m] - error[s, reference]; k++
      }
      if (k < 2) { printf "  %-14s fewer than 2 seeds\n", m; continue }
      mean /= k
      var = 0
      for (s in seeds) if (((s, m) in error) && ((s, reference) in error))
        var += (error[s, m] - error[s, reference] - mean) ^ 2
      half = quantile(k - 1) * sqrt(var / (k - 1) / k)
      printf "  %-14s %+.3f [%+.3f, %+.3f]%s\n", m, mean, mean - half, mean + half,
             (k < n) ? sprintf(" (%d seeds)", k) : ""
    }
  }'
