#!/usr/bin/env bash
# The fuzzing step of CI: the libFuzzer targets of fuzz/ built with clang under
# AddressSanitizer and UndefinedBehaviorSanitizer (build-fuzz), each run on its regression corpus
# (tests/fuzz/NAME/: always, every file once) and then for a bounded time from the example
# dataset's seeds (FUZZ_SECONDS, default 30). A crash, a sanitizer report, an input that takes
# over 10 s or a leak fails the step; the input is left in build-fuzz/findings/NAME/ (add it to
# tests/fuzz/NAME/ once fixed).
#
#   .ci/fuzz.sh                 build, regression corpora, 30 s per target
#   FUZZ_SECONDS=0 .ci/fuzz.sh  build and regression corpora only
# .ci/run calls it after the tests: about 10 min on a busy 2-core machine with a cold ccache (7 to
# build, 3 to fuzz); the six targets found nothing in their regression corpora or in 30 s each.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-30}
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DRIGIDCAL_SANITIZE=address,undefined \
  -DRIGIDCAL_FUZZ=ON -DRIGIDCAL_BUILD_TESTS=OFF -DRIGIDCAL_WITH_ROS=OFF "${launcher[@]}" > /dev/null
cmake --build build-fuzz -j"$(nproc)" --target rigidcal_fuzzers
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
for file in dataset.yaml touches.csv captures.csv camera.yaml truth.yaml calibration.yaml; do
  name=${file//./_}
  fuzzer=build-fuzz/fuzz/fuzz_$name
  findings=build-fuzz/findings/$name
  mkdir -p "$findings"
  regression=(tests/fuzz/"$name"/*)
  echo "fuzz $name: ${#regression[@]} regression inputs"
  "$fuzzer" -timeout=10 -rss_limit_mb=4096 -artifact_prefix="$findings/" "${regression[@]}" 2>&1 | tail -n 2
  if ((seconds > 0)); then
    corpus=build-fuzz/corpus/$name
    mkdir -p "$corpus"
    seeds=()
    [ -f "examples/synthetic/$file" ] && seeds=(examples/synthetic)
    "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix="$findings/" "$corpus" tests/fuzz/"$name" "${seeds[@]}" 2>&1 |
      grep -E "^(stat::number_of_executed_units|stat::new_units_added|==|SUMMARY|Done)" || true
    [ -z "$(ls -A "$findings")" ] || { echo "fuzz $name: findings in $findings" >&2; exit 1; }
  fi
done
