#!/usr/bin/env bash
# The sanitizer step of CI: a second tree, build-asan, with AddressSanitizer (and its
# LeakSanitizer) and UndefinedBehaviorSanitizer (-DRIGIDCAL_SANITIZE=address,undefined, -O1), and
# the unit, cli and sim tests run in it. Only those labels' executables are built (the targets
# rigidcal_tests_LABEL; the accuracy tests and the speed benchmarks are not run here). The first
# error a sanitizer finds fails its test: -fno-sanitize-recover and halt_on_error. The only
# suppressions are Mesa's and EGL's own leaks, each with its reason, in .ci/lsan.supp.
#
#   .ci/sanitize.sh            configure, build, test (ccache is used when installed)
set -euo pipefail
cd "$(dirname "$0")/.."
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DRIGIDCAL_SANITIZE=address,undefined \
  "${launcher[@]}" > /dev/null
# Wall time and CPU time of each part: the CPU time is what a 2-core machine of its own would need
# (about half of it in wall time with -j2), whatever else the machine was doing.
TIMEFORMAT="sanitize: build %R s wall, %U s user + %S s sys CPU"
time cmake --build build-asan -j"$(nproc)" --target rigidcal_tests_unit rigidcal_tests_cli rigidcal_tests_sim
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$PWD/.ci/lsan.supp:print_suppressions=0
TIMEFORMAT="sanitize: tests %R s wall, %U s user + %S s sys CPU"
time ctest --test-dir build-asan -L '^(unit|cli|sim)$' --output-on-failure -j"$(nproc)" --timeout 900
