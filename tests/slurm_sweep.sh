#!/usr/bin/env bash
# The example Slurm scripts under a real single-node Slurm (ctest label `slurm`; tests/slurm_cluster.sh
# starts it, with its own slurm.conf, in WORK_DIR). A small fast-mode sweep (3 levels x 6 trials,
# one thread) run whole is the reference; then
#   1. by hand, as sweep/README.md says: `sbatch --array=0-2 examples/sweeps/slurm_array.sh SWEEP
#      parts 3`. Part 1 is scancelled and part 2 requeued (`scontrol requeue`, as a preemption does),
#      each once it has finished a trial. Part 2 must start again by itself, resume its finished
#      trials and append to its log. A merge then must refuse (naming part 1 and the sbatch that
#      reruns it) and write nothing. `sbatch --array=1 --export=RIGIDCAL=...` (none of the user's
#      environment, as README says for --export=NONE) must rerun part 1 only, resuming its
#      finished trials, and `rigidcal merge` must give the reference's rows.csv and sweep.yaml byte
#      for byte. A task with neither RIGIDCAL nor rigidcal on PATH must fail with exit 2 and say why.
#   2. examples/sweeps/slurm_submit.sh with a RIGIDCAL relative to the folder it is run in (it must
#      make it absolute): its chained merge job must complete after the array and write the same
#      bytes, and the figures.
#   3. slurm_submit.sh again with `--export=NONE` (which must not take RIGIDCAL from the tasks)
#      and one task scancelled: the other tasks must complete, the merge job must be cancelled
#      (--kill-on-invalid-dep) and nothing merged.
# Each job asks for one CPU (the script's 2 are more than a 2-core machine runs side by side).
# Skipped (exit 77) when Slurm cannot start here (not root, slurm-wlm or munge not installed).
# Usage: slurm_sweep.sh RIGIDCAL_BINARY WORK_DIR
set -euo pipefail
trap 'echo "FAILED: line $LINENO: $BASH_COMMAND" >&2' ERR
rigidcal=$(realpath "$1")
work=$2
tests_dir=$(dirname "$(realpath "$0")")
sweeps_dir=$(realpath "$tests_dir/../examples/sweeps")
rm -rf "$work"
mkdir -p "$work"
cd "$work"

source "$tests_dir/slurm_cluster.sh"

fail() {
  echo "FAILED: $*" >&2
  exit 1
}
# Waits until none of the given jobs (ids, array tasks included) is pending, running or completing.
wait_jobs() {
  local ids
  ids=$(
    IFS=,
    echo "$*"
  )
  for _ in $(seq 1 1200); do
    [ -z "$(squeue -h -j "$ids" 2> /dev/null)" ] && return 0
    sleep 0.5
  done
  squeue
  slurm_logs
  fail "jobs $ids still queued after 10 min"
}
# A job's state and exit code, "STATE EXIT:SIGNAL" (slurmctld keeps a finished job MinJobAge,
# 300 s by default), and its restarts.
job_state() {
  local record
  record=$(scontrol -o show job "$1") || fail "scontrol show job $1: $record"
  echo "$(grep -o 'JobState=[A-Z_]*' <<< "$record" | cut -d= -f2) $(grep -o ' ExitCode=[0-9:]*' <<< "$record" | cut -d= -f2)"
}
restarts() { scontrol -o show job "$1" | grep -o 'Restarts=[0-9]*' | cut -d= -f2; }
expect_completed() {
  local state
  state=$(job_state "$1")
  [ "$state" = "COMPLETED 0:0" ] || fail "job $1: $state; its log: $(cat "$2" 2> /dev/null)"
}
# Finished trials in a part's table (rows, the header aside, over the rows per trial).
finished_trials() {
  if [ -f "$1" ]; then echo $((($(wc -l < "$1") - 1) / rows_per_trial)); else echo 0; fi
}
# The trials a sweep's log says it found done when it started (its summary line), or "none".
found_done() { sed -nE 's/^[0-9]+ trials \([0-9]+ run now, ([0-9]+) found done.*/\1/p' "$1" | tail -n 1; }
# Waits until job $1 runs and its table $2 holds at least one finished trial, or fails.
wait_one_trial() {
  for _ in $(seq 1 2400); do
    [ "$(squeue -h -j "$1" -o %T 2> /dev/null)" = RUNNING ] && (($(finished_trials "$2") >= 1)) && return 0
    sleep 0.05
  done
  slurm_logs
  fail "job $1 did not finish a trial of $2 in 120 s"
}
# Stops job $1 with command $2 ($3: what) once it has finished a trial, or fails when the part
# ran to its end before the command reached it.
stop_part_way() {
  wait_one_trial "$1" "$2"
  local command=$3
  $command "$1"
  local left=$(($(finished_trials "$2")))
  ((left < trials_per_part)) || fail "$1 finished its part before '$command' (trials too fast?)"
}

cat > sweep.yaml << 'EOF'
sensor: analytic
seed: 5
trials: 6
benchmarks: []
sources:
  touch_placement_mm: [0.1, 1]
  depth_scale_bias: [-0.02]
EOF
trials_per_part=6

"$rigidcal" sweep --config sweep.yaml --out whole --threads 1 > whole.log 2>&1 ||
  fail "the reference sweep: $(cat whole.log)"
rows_per_trial=$((($(wc -l < whole/rows.csv) - 1) / 18))
echo "reference: 18 trials, $rows_per_trial rows each"

# 1. By hand.
export RIGIDCAL=$rigidcal
array=$(sbatch --parsable --array=0-2 --cpus-per-task=1 "$sweeps_dir/slurm_array.sh" sweep.yaml parts 3)
array=${array%%;*}
echo "array job $array"
stop_part_way "${array}_1" parts/part-001-of-003.csv scancel
stop_part_way "${array}_2" parts/part-002-of-003.csv "scontrol requeue"
wait_jobs "$array"
state=$(job_state "${array}_1")
[[ $state == CANCELLED* ]] || fail "part 1 was not cancelled: $state"
cancelled_with=$(finished_trials parts/part-001-of-003.csv)
echo "part 1 scancelled ($state) with $cancelled_with of $trials_per_part trials"
expect_completed "${array}_0" "rigidcal-sweep-${array}_0.log"
log=rigidcal-sweep-${array}_2.log
expect_completed "${array}_2" "$log"
cat "$log"
[ "$(restarts "${array}_2")" = 1 ] || fail "part 2 was not restarted once by the requeue"
(($(grep -c "part 2 of 3" "$log") == 2)) || fail "part 2's log does not hold both runs (--open-mode=append)"
resumed=$(found_done "$log")
((resumed >= 1 && resumed < trials_per_part)) ||
  fail "the requeued part 2 found ${resumed:-no} trials done, not 1 to $((trials_per_part - 1))"

if "$rigidcal" merge parts --out early > early.log 2>&1; then fail "merge of an unfinished part exited 0"; fi
cat early.log
grep -q "part-001-of-003" early.log || fail "merge does not name the unfinished part"
grep -q "sbatch --array=1 examples/sweeps/slurm_array.sh SWEEP.yaml parts 3" early.log ||
  fail "merge does not say how to rerun the part under Slurm"
[ ! -e early ] || fail "merge refused but left early/ behind"

# Part 1 again, the one index, with none of the user's environment but RIGIDCAL.
unset RIGIDCAL
again=$(sbatch --parsable --array=1 --cpus-per-task=1 --export=RIGIDCAL="$rigidcal" \
  "$sweeps_dir/slurm_array.sh" sweep.yaml parts 3)
again=${again%%;*}
# And one with no RIGIDCAL and a PATH without rigidcal: it must fail and say why.
lost=$(sbatch --parsable --array=0 --cpus-per-task=1 --export=PATH=/usr/bin:/bin \
  "$sweeps_dir/slurm_array.sh" sweep.yaml lost 3)
lost=${lost%%;*}
wait_jobs "$again" "$lost"
log=rigidcal-sweep-${again}_1.log
expect_completed "${again}_1" "$log"
cat "$log"
grep -q "part 1 of 3" "$log" || fail "the resubmitted index did not run part 1 of 3"
[ "$(found_done "$log")" = "$cancelled_with" ] ||
  fail "the resubmitted part 1 did not resume its $cancelled_with finished trials"
[ "$(ls parts)" = "$(printf 'part-00%s-of-003.%s\n' 0 csv 0 yaml 1 csv 1 yaml 2 csv 2 yaml)" ] ||
  fail "parts/ holds other files than the 3 parts: $(ls parts)"
state=$(job_state "${lost}_0")
[ "$state" = "FAILED 2:0" ] || fail "a task without the binary: $state, not FAILED 2:0"
grep -q "'rigidcal' not found (PATH=/usr/bin:/bin): set RIGIDCAL" "rigidcal-sweep-${lost}_0.log" ||
  fail "a task without the binary does not say so: $(cat "rigidcal-sweep-${lost}_0.log")"
[ ! -e lost ] || fail "a task without the binary left lost/ behind"

"$rigidcal" merge parts --out merged > merge.log 2>&1 || fail "merge: $(cat merge.log)"
cmp whole/rows.csv merged/rows.csv || fail "merged rows.csv differs from the whole sweep's"
cmp whole/sweep.yaml merged/sweep.yaml || fail "merged sweep.yaml differs from the whole sweep's"
echo "by hand: scancel, requeue, one index again, merge: rows.csv and sweep.yaml equal the whole sweep's"

# 2. slurm_submit.sh: the array and its chained merge job, RIGIDCAL relative to here.
submit() {
  local parts_dir=$1 out=$2
  shift 2
  RIGIDCAL=$(realpath --relative-to=. "$rigidcal") "$sweeps_dir/slurm_submit.sh" sweep.yaml \
    "$parts_dir" 3 "$out" --cpus-per-task=1 "$@" | tee "submit-$parts_dir.log" >&2
  sed -E 's/^array job ([0-9]+) .*merge job ([0-9]+) .*/\1 \2/' "submit-$parts_dir.log"
}
read -r array_b merge_b < <(submit parts_b merged_b | tail -n 1)
[[ $array_b =~ ^[0-9]+$ && $merge_b =~ ^[0-9]+$ ]] || fail "slurm_submit.sh printed no job ids"
wait_jobs "$array_b" "$merge_b"
for index in 0 1 2; do
  expect_completed "${array_b}_$index" "rigidcal-sweep-${array_b}_$index.log"
done
expect_completed "$merge_b" "rigidcal-merge-$merge_b.log"
cat "rigidcal-merge-$merge_b.log"
cmp whole/rows.csv merged_b/rows.csv || fail "slurm_submit.sh's rows.csv differs from the whole sweep's"
cmp whole/sweep.yaml merged_b/sweep.yaml || fail "slurm_submit.sh's sweep.yaml differs from the whole sweep's"
[ -f merged_b/plots/report.md ] || fail "the merge job drew no figures"
echo "slurm_submit.sh: array, then its merge job: rows.csv and sweep.yaml equal the whole sweep's"

# 3. --export=NONE, and a task of the array cancelled: the merge job must not run.
read -r array_c merge_c < <(submit parts_c merged_c --export=NONE | tail -n 1)
stop_part_way "${array_c}_0" parts_c/part-000-of-003.csv scancel
wait_jobs "$array_c" "$merge_c"
for index in 1 2; do
  expect_completed "${array_c}_$index" "rigidcal-sweep-${array_c}_$index.log"
done
state=$(job_state "$merge_c")
[[ $state == CANCELLED* ]] || fail "the merge job after a cancelled task: $state, not CANCELLED"
[ ! -e merged_c ] || fail "the merge job after a cancelled task left merged_c/ behind"
echo "slurm_submit.sh --export=NONE: the tasks ran; one cancelled, the merge job cancelled ($state), nothing merged"
