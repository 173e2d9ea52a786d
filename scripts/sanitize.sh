#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (GCC's, the compiler of the release build), in a build of its own:
#   scripts/sanitize.sh [CTEST ARGS...]      e.g. -R safe-io
# Every ctest test runs, the fuzz corpora replayed among them, with the binary,
# the plugins and the tests all instrumented. A report fails the test that
# triggered it: UBSan stops at its first (-fno-sanitize-recover), ASan at
# its first error, LeakSanitizer at exit. libstdc++'s own checks are on
# too (_GLIBCXX_ASSERTIONS: an index past a vector's or a span's size, which
# ASan misses while it is inside the capacity).
#
# -O1 -g1 (line tables, enough for the reports' file:line), not -O2 -g:
# compiling one kernel's scheme file with the sanitizers took 497 s of CPU
# at -O2 -g and 311 s at -O1 -g1 (scheme_KernelM4.cpp, GCC 12, 2026-12-21),
# and the six of them are most of this build; the suite itself took about
# as long at -O1 (409 s on 2 cores, 395 s at -O2).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SPHTUBE_ASAN_BUILD:-$top/build-asan}
bash "$top/scripts/install-deps.sh"
flags="-O1 -g1 -DNDEBUG"
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPHTUBE_SANITIZE=ON \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags -D_GLIBCXX_ASSERTIONS" >/dev/null
nice cmake --build "$build" -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$build"
ctest --output-on-failure -j"$(nproc)" "$@"
