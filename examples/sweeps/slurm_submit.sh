#!/usr/bin/env bash
# Submits a sweep to Slurm: an array of N tasks (examples/sweeps/slurm_array.sh: task i runs part i
# of N into PARTS_DIR) and a merge job that starts when every task has succeeded (afterok) and joins
# the parts into OUT_DIR (rows.csv, sweep.yaml, plots/). Prints both job ids.
#
#   examples/sweeps/slurm_submit.sh SWEEP.yaml PARTS_DIR N OUT_DIR [sbatch options...]
#   examples/sweeps/slurm_submit.sh examples/sweeps/touch_placement_mm.yaml parts/ 10 results/my-sweep -p short
#
# The binary: RIGIDCAL (here a relative path is fine: it is made absolute now, and passed to the jobs)
# or `rigidcal` on PATH. The extra sbatch options go to both jobs (partition, account, ...); an
# --export among them (NONE, ALL or a list of variables) is kept, with RIGIDCAL added to it for the
# array (without one: the whole environment, sbatch's default, and RIGIDCAL).
# If a task fails, the merge job is cancelled (--kill-on-invalid-dep): rerun that index,
#   sbatch --array=i examples/sweeps/slurm_array.sh SWEEP.yaml PARTS_DIR N
# then merge by hand: rigidcal merge PARTS_DIR --out OUT_DIR. Everything named here must be on a
# filesystem every node sees at the same path (sweep/README.md).
set -euo pipefail
fail() {
  echo "slurm_submit.sh: $*" >&2
  exit 2
}
(($# >= 4)) || fail "usage: slurm_submit.sh SWEEP.yaml PARTS_DIR N OUT_DIR [sbatch options...]"
config=$1 parts_dir=$2 parts=$3 out=$4
shift 4
[[ $parts =~ ^[1-9][0-9]*$ ]] || fail "N='$parts' is not a number of parts >= 1"
[ -f "$config" ] || fail "no sweep file $config"
rigidcal=$(command -v "${RIGIDCAL:-rigidcal}") ||
  fail "'${RIGIDCAL:-rigidcal}' not found: set RIGIDCAL to the binary or put rigidcal on PATH"
rigidcal=$(realpath "$rigidcal")
# sbatch splits --export's value at commas.
[[ $rigidcal != *,* ]] || fail "the binary's path $rigidcal holds a comma, which sbatch --export cannot pass"
here=$(dirname "$(realpath "$0")")
# The array's options: the extra ones, their --export (sbatch takes the last one given, so
# appending ours would drop the user's, and theirs would drop RIGIDCAL) merged with RIGIDCAL.
export_value=ALL
array_options=()
options=("$@")
while (($#)); do
  case $1 in
    --export=*) export_value=${1#--export=} ;;
    --export)
      (($# >= 2)) || fail "--export needs a value (NONE, ALL or VARIABLES)"
      export_value=$2
      shift
      ;;
    *) array_options+=("$1") ;;
  esac
  shift
done
if [ "$export_value" = NONE ]; then
  export_value=RIGIDCAL=$rigidcal # none of the environment but RIGIDCAL
else
  export_value=$export_value,RIGIDCAL=$rigidcal
fi
array=$(sbatch --parsable --array=0-$((parts - 1)) --export="$export_value" "${array_options[@]}" \
  "$here/slurm_array.sh" "$config" "$parts_dir" "$parts")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --kill-on-invalid-dep=yes \
  --job-name=rigidcal-merge --output=rigidcal-merge-%j.log --open-mode=append "${options[@]}" \
  --wrap "$(printf '%q ' "$rigidcal" merge "$parts_dir" --out "$out")")
merge=${merge%%;*}
echo "array job $array (parts 0..$((parts - 1)) into $parts_dir), merge job $merge (into $out, after every part)"
