#!/usr/bin/env bash
# A sweep on a Slurm cluster: array task i runs part i of N (the array is 0..N-1, N given here), so
# that a resubmitted index reruns that part only. examples/sweeps/slurm_submit.sh submits the array
# and a merge job chained to it (afterok); by hand:
#
#   sbatch --array=0-9 examples/sweeps/slurm_array.sh SWEEP.yaml parts/ 10
#   sbatch --array=2   examples/sweeps/slurm_array.sh SWEEP.yaml parts/ 10   # part 2 again (it resumes)
#   rigidcal merge parts/ --out results/my-sweep                            # when every part is done
#
# The binary: RIGIDCAL, an absolute path (sbatch passes your environment by default; with
# --export=NONE nothing of it arrives: give --export=RIGIDCAL=/abs/path/rigidcal), else `rigidcal`
# on the job's PATH. Paths to SWEEP.yaml and OUT_DIR are relative to the folder sbatch was run in.
# Everything must be on a filesystem every node sees at the same path: this script, the binary,
# SWEEP.yaml (and the cell file it names), OUT_DIR and the log (sweep/README.md).
# --threads defaults to the CPUs the task was given (SLURM_CPUS_PER_TASK). A task that is preempted
# and requeued resumes where it stopped, and appends to its log.
#
# The same without Slurm, with GNU parallel (4 parts, one thread each):
#   parallel rigidcal sweep --config SWEEP.yaml --out parts/ --threads 1 --shard {}/4 ::: 0 1 2 3
#
#SBATCH --job-name=rigidcal-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=rigidcal-sweep-%A_%a.log
set -euo pipefail
usage="usage: sbatch --array=0-\$((N-1)) slurm_array.sh SWEEP.yaml OUT_DIR N"
fail() {
  echo "slurm_array.sh: $*" >&2
  exit 2
}
(($# == 3)) || fail "$usage"
config=$1 out=$2 parts=$3
[[ $parts =~ ^[1-9][0-9]*$ ]] || fail "N='$parts' is not a number of parts >= 1; $usage"
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] ||
  fail "SLURM_ARRAY_TASK_ID is not set: not an array task; submit with sbatch --array=0-$((parts - 1))"
id=$SLURM_ARRAY_TASK_ID
[[ $id =~ ^[0-9]+$ ]] && ((id < parts)) ||
  fail "array index $id is not a part of 0..$((parts - 1)) (the array must be 0-$((parts - 1)), or indices of it)"
rigidcal=${RIGIDCAL:-rigidcal}
if [[ $rigidcal == */* && $rigidcal != /* ]]; then
  fail "RIGIDCAL=$rigidcal is a relative path (it would depend on where the job starts): give an absolute path, or put rigidcal on PATH"
fi
command -v "$rigidcal" > /dev/null ||
  fail "'$rigidcal' not found (PATH=$PATH): set RIGIDCAL to the binary's absolute path (sbatch --export=ALL,RIGIDCAL=/abs/path/rigidcal) or put it on PATH"
exec "$rigidcal" sweep --config "$config" --out "$out" --shard "$id/$parts" --no-plot
