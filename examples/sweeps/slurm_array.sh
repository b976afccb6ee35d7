#!/usr/bin/env bash
# A sweep on a Slurm cluster: one part per array task. rigidcal takes the part from
# SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT (keep the array contiguous:
# 0-9 or 1-10, no step). A task that is preempted and requeued resumes where it stopped.
#
#   sbatch examples/sweeps/slurm_array.sh examples/sweeps/touch_placement_mm.yaml parts/
#   build/cli/rigidcal merge parts/ --out results/my-sweep      # when every task is done
#
# The same without Slurm, with GNU parallel (4 parts, one thread each):
#   parallel build/cli/rigidcal sweep --config SWEEP.yaml --out parts/ --threads 1 --shard {}/4 ::: 0 1 2 3
#
#SBATCH --job-name=rigidcal-sweep
#SBATCH --array=0-9
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=rigidcal-sweep-%A_%a.log
set -euo pipefail
config=${1:?usage: slurm_array.sh SWEEP.yaml OUT_DIR}
out=${2:?usage: slurm_array.sh SWEEP.yaml OUT_DIR}
rigidcal=${RIGIDCAL:-build/cli/rigidcal}
exec "$rigidcal" sweep --config "$config" --out "$out" --threads "${SLURM_CPUS_PER_TASK:-1}" --no-plot
