#!/usr/bin/env bash
# The fuzzing step of CI: the libFuzzer targets of fuzz/, built in the sanitized tree of
# .ci/asan-tree.sh (clang, AddressSanitizer and UndefinedBehaviorSanitizer; build-asan, which
# .ci/sanitize.sh has built just before in .ci/run), one per reader of a user's files, each run on
# its regression corpus (tests/fuzz/NAME/ and its seeds: always, every file once) and then for a
# bounded time from its seeds, the repository's own files of that kind (the table below;
# FUZZ_SECONDS per target, default 30). As many targets run at once as there are cores. A crash, a
# sanitizer report, an input that takes over 10 s or a leak fails the step; the input is left in
# build-asan/findings/NAME/ (add it to tests/fuzz/NAME/ once fixed).
#
#   .ci/fuzz.sh                 build, regression corpora, 30 s per target
#   FUZZ_SECONDS=0 .ci/fuzz.sh  build and regression corpora only
# Until session 8, five of the targets (no tests/fuzz/NAME/ folder) never fuzzed: libFuzzer given
# a path that is not a folder only runs its inputs. This step now refuses that. fuzz_mcap then
# found two bugs in 30 s (tests/fuzz/mcap/); a hand-made input of 10,000 nested arrays, one in the
# JSON reader (tests/fuzz/dvrk_json/: longer than libFuzzer's default -max_len from these seeds).
set -euo pipefail
shopt -s nullglob  # a seed pattern that matches nothing is no input
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-30}
# shellcheck source=.ci/asan-tree.sh
source .ci/asan-tree.sh
cmake --build "$asan_tree" -j"$(nproc)" --target rigidcal_fuzzers
# Each fuzzer copies the example dataset into a folder of its own under TMPDIR
# (rigidcal-fuzz-PID): here a temporary folder of this run, removed when the step ends, whether it
# passes, fails or is interrupted.
scratch=$(mktemp -d "${TMPDIR:-/tmp}/rigidcal-fuzz-step.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
export TMPDIR=$scratch
# Each target and its seeds: the files of the repository that are that kind of input.
declare -A seeds=(
  [dataset_yaml]="examples/synthetic/dataset.yaml" [touches_csv]="examples/synthetic/touches.csv"
  [captures_csv]="examples/synthetic/captures.csv" [camera_yaml]="examples/synthetic/camera.yaml"
  [truth_yaml]="examples/synthetic/truth.yaml" [calibration_yaml]=""
  [cell_yaml]="models/*.yaml tests/ros_sim_cell.yaml" [sweep_yaml]="examples/sweeps/*.yaml"
  [record_yaml]="rig/ros/record.yaml tests/ros_record_*.yaml"
  [color_png]="" [depth_png]="" [dvrk_json]="scenarios/test/data/*.json"
  [mcap]="bag/test/data/*.mcap")
# One target: its regression inputs, then (FUZZ_SECONDS > 0) fuzzing; non-zero when it failed.
fuzz_target() {
  local name=$1 fuzzer findings seed_dir regression corpus dirs log
  fuzzer=$asan_tree/fuzz/fuzz_$name
  findings=$asan_tree/findings/$name
  seed_dir=$asan_tree/seeds/$name
  rm -rf "$seed_dir"
  mkdir -p "$findings" "$seed_dir"
  # shellcheck disable=SC2086  # the globs of the table
  for seed in ${seeds[$name]}; do cp "$seed" "$seed_dir/"; done
  regression=(tests/fuzz/"$name"/* "$seed_dir"/*)
  # Without inputs libFuzzer would fuzz without end: a target without any is a mistake here.
  ((${#regression[@]} > 0)) || { echo "fuzz $name: no regression inputs or seeds" >&2; return 1; }
  echo "fuzz $name: ${#regression[@]} regression inputs"
  "$fuzzer" -timeout=10 -rss_limit_mb=4096 -artifact_prefix="$findings/" "${regression[@]}" 2>&1 | tail -n 2
  if ((seconds > 0)); then
    corpus=$asan_tree/corpus/$name
    mkdir -p "$corpus"
    # Folders only: given a path that is not a folder (a target without tests/fuzz/NAME/),
    # libFuzzer runs its arguments once as inputs and does not fuzz at all.
    dirs=("$corpus" "$seed_dir")
    [ -d tests/fuzz/"$name" ] && dirs+=(tests/fuzz/"$name")
    log=$scratch/$name.log
    "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix="$findings/" "${dirs[@]}" > "$log" 2>&1 || true
    grep -E "^(stat::number_of_executed_units|stat::new_units_added|==|SUMMARY|Done)" "$log" || true
    if grep -q "fuzzing was not performed" "$log"; then
      echo "fuzz $name: libFuzzer only ran its inputs, it did not fuzz" >&2
      return 1
    fi
    [ -z "$(ls -A "$findings")" ] || { echo "fuzz $name: findings in $findings" >&2; return 1; }
  fi
}

# The targets, as many at once as there are cores (each writes its report to the scratch folder,
# printed when it ends, in the table's order); the step fails at the end if any failed.
names=(dataset_yaml touches_csv captures_csv camera_yaml truth_yaml calibration_yaml
  cell_yaml sweep_yaml record_yaml color_png depth_png dvrk_json mcap)
jobs=$(nproc)
failed=()
pids=()
for ((i = 0; i < ${#names[@]}; ++i)); do
  fuzz_target "${names[i]}" > "$scratch/${names[i]}.out" 2>&1 &
  pids[i]=$!
  # Before starting target i + 1, wait for target i + 1 - jobs (the oldest still running).
  done_index=$((i + 1 - jobs))
  if ((done_index >= 0)); then
    wait "${pids[done_index]}" || failed+=("${names[done_index]}")
    cat "$scratch/${names[done_index]}.out"
  fi
done
for ((j = (${#names[@]} > jobs ? ${#names[@]} - jobs + 1 : 0); j < ${#names[@]}; ++j)); do
  wait "${pids[j]}" || failed+=("${names[j]}")
  cat "$scratch/${names[j]}.out"
done
if ((${#failed[@]})); then
  echo "fuzz: failed: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: all ${#names[@]} targets passed"
