#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (GCC's, the compiler of the release build), in a build of its own:
#   scripts/sanitize.sh [CTEST ARGS...]      e.g. -R safe-io
# Every ctest test runs, the fuzz corpora replayed among them, with the binary,
# the plugins and the tests all instrumented. A report fails the test that
# triggered it: UBSan stops at its first (-fno-sanitize-recover), ASan at
# its first error, LeakSanitizer at exit.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SPHTUBE_ASAN_BUILD:-$top/build-asan}
bash "$top/scripts/install-deps.sh"
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPHTUBE_SANITIZE=ON >/dev/null
nice cmake --build "$build" -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$build"
ctest --output-on-failure -j"$(nproc)" "$@"
