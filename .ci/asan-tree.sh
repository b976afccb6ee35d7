#!/usr/bin/env bash
# Configures build-asan, the one sanitized tree of CI's last two steps (.ci/sanitize.sh runs the
# unit, cli and sim tests in it, .ci/fuzz.sh the libFuzzer targets): clang 14 with
# AddressSanitizer (and its LeakSanitizer) and UndefinedBehaviorSanitizer, -O1 -g1, and the fuzz
# targets (-DRIGIDCAL_FUZZ=ON; libFuzzer's coverage instrumentation on the parsers' code only,
# fuzz/CMakeLists.txt), so that the fuzzers and the tests share one build: two trees (gcc for the
# tests, clang for the fuzzers) compiled the libraries twice and took CI to 4774 s of its 5400 s.
# Sourced: the caller then runs cmake --build build-asan with the targets it needs.
asan_tree=build-asan
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B "$asan_tree" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DRIGIDCAL_SANITIZE=address,undefined \
  -DRIGIDCAL_FUZZ=ON "${launcher[@]}" > /dev/null
# The sanitizers' run-time options, for the tests and the fuzzers alike. The first error fails:
# halt_on_error (and -fno-sanitize-recover=all at compile time).
# intercept_tls_get_addr=0: the runtimes of GCC up to 13 and LLVM up to 16 (Debian 12 has GCC 12 and
# LLVM 14) take a dynamic TLS block whose start lies 16 bytes past a page boundary for a pre-2.25
# glibc block with a header, read the two words before it as an address and a size, and
# LeakSanitizer's tracer then dies on them at exit ("Tracer caught signal 11", "LeakSanitizer has
# encountered a fatal error"), after a test that passed. Mesa's driver, dlopen'ed by EGL, has
# dynamic TLS: session 8's CI failed two rendering tests this way (CalibrationView.*, the same
# addr=0x2978 in both), though they passed on this machine. The cost: LeakSanitizer no longer scans
# dynamic TLS for pointers, so memory that only a dlopen'ed library's thread-local variable points
# to could be reported as a leak (none is; .ci/lsan.supp would take such a leak of Mesa's with
# its reason).
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:intercept_tls_get_addr=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$PWD/.ci/lsan.supp:print_suppressions=0
