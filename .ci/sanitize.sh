#!/usr/bin/env bash
# The sanitizer step of CI: the tree of .ci/asan-tree.sh (clang, AddressSanitizer with
# LeakSanitizer, UndefinedBehaviorSanitizer, -O1) and the unit, cli and sim tests run in it. Only
# those labels' executables and the fuzzers are built (the targets rigidcal_tests_LABEL and
# rigidcal_fuzzers; the accuracy tests and the speed benchmarks are not run here). The first error
# a sanitizer finds fails its test. The only suppressions are Mesa's and EGL's own leaks, each with
# its reason, in .ci/lsan.supp.
#
#   .ci/sanitize.sh            configure, build, test (ccache is used when installed)
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=.ci/asan-tree.sh
source .ci/asan-tree.sh
# Wall time and CPU time of each part: the CPU time is what a 2-core machine of its own would need
# (about half of it in wall time with -j2), whatever else the machine was doing.
TIMEFORMAT="sanitize: build %R s wall, %U s user + %S s sys CPU"
time cmake --build "$asan_tree" -j"$(nproc)" \
  --target rigidcal_tests_unit rigidcal_tests_cli rigidcal_tests_sim rigidcal_fuzzers
TIMEFORMAT="sanitize: tests %R s wall, %U s user + %S s sys CPU"
time ctest --test-dir "$asan_tree" -L '^(unit|cli|sim)$' --output-on-failure -j"$(nproc)" --timeout 900
