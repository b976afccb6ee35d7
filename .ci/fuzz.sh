#!/usr/bin/env bash
# The fuzzing step of CI: the libFuzzer targets of fuzz/ built with clang under
# AddressSanitizer and UndefinedBehaviorSanitizer (build-fuzz), one per reader of a user's files,
# each run on its regression corpus (tests/fuzz/NAME/ and its seeds: always, every file once) and
# then for a bounded time from its seeds, the repository's own files of that kind (the table
# below; FUZZ_SECONDS per target, default 30). A crash, a sanitizer report, an input that takes
# over 10 s or a leak fails the step; the input is left in build-fuzz/findings/NAME/ (add it to
# tests/fuzz/NAME/ once fixed).
#
#   .ci/fuzz.sh                 build, regression corpora, 30 s per target
#   FUZZ_SECONDS=0 .ci/fuzz.sh  build and regression corpora only
# .ci/run calls it after the tests. The six dataset-file targets took about 10 min on a busy 2-core
# machine with a cold ccache (7 to build, 3 to fuzz); the seven others add the simulator's library
# to the build and 3.5 min of fuzzing. Until session 8, five of them (no tests/fuzz/NAME/ folder)
# never fuzzed: libFuzzer given a path that is not a folder only runs its inputs. This step now
# refuses that. fuzz_mcap
# then found two bugs in 30 s (tests/fuzz/mcap/).
set -euo pipefail
shopt -s nullglob  # a seed pattern that matches nothing is no input
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-30}
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DRIGIDCAL_SANITIZE=address,undefined \
  -DRIGIDCAL_FUZZ=ON -DRIGIDCAL_BUILD_TESTS=OFF -DRIGIDCAL_WITH_ROS=OFF "${launcher[@]}" > /dev/null
cmake --build build-fuzz -j"$(nproc)" --target rigidcal_fuzzers
# Each fuzzer copies the example dataset into a folder of its own under TMPDIR
# (rigidcal-fuzz-PID): here a temporary folder of this run, removed when the step ends, whether it
# passes, fails or is interrupted.
scratch=$(mktemp -d "${TMPDIR:-/tmp}/rigidcal-fuzz-step.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
export TMPDIR=$scratch
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Each target and its seeds: the files of the repository that are that kind of input.
declare -A seeds=(
  [dataset_yaml]="examples/synthetic/dataset.yaml" [touches_csv]="examples/synthetic/touches.csv"
  [captures_csv]="examples/synthetic/captures.csv" [camera_yaml]="examples/synthetic/camera.yaml"
  [truth_yaml]="examples/synthetic/truth.yaml" [calibration_yaml]=""
  [cell_yaml]="models/*.yaml tests/ros_sim_cell.yaml" [sweep_yaml]="examples/sweeps/*.yaml"
  [record_yaml]="rig/ros/record.yaml tests/ros_record_*.yaml"
  [color_png]="" [depth_png]="" [dvrk_json]="scenarios/test/data/*.json"
  [mcap]="bag/test/data/*.mcap")
for name in dataset_yaml touches_csv captures_csv camera_yaml truth_yaml calibration_yaml \
  cell_yaml sweep_yaml record_yaml color_png depth_png dvrk_json mcap; do
  fuzzer=build-fuzz/fuzz/fuzz_$name
  findings=build-fuzz/findings/$name
  seed_dir=build-fuzz/seeds/$name
  rm -rf "$seed_dir"
  mkdir -p "$findings" "$seed_dir"
  # shellcheck disable=SC2086  # the globs of the table
  for seed in ${seeds[$name]}; do cp "$seed" "$seed_dir/"; done
  regression=(tests/fuzz/"$name"/* "$seed_dir"/*)
  # Without inputs libFuzzer would fuzz without end: a target without any is a mistake here.
  ((${#regression[@]} > 0)) || { echo "fuzz $name: no regression inputs or seeds" >&2; exit 1; }
  echo "fuzz $name: ${#regression[@]} regression inputs"
  "$fuzzer" -timeout=10 -rss_limit_mb=4096 -artifact_prefix="$findings/" "${regression[@]}" 2>&1 | tail -n 2
  if ((seconds > 0)); then
    corpus=build-fuzz/corpus/$name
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
      exit 1
    fi
    [ -z "$(ls -A "$findings")" ] || { echo "fuzz $name: findings in $findings" >&2; exit 1; }
  fi
done
