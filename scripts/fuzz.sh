#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (ASan, UBSan and
# coverage in the library and the plugins they reach) in build-fuzz/, and
# runs each for a fixed number of inputs:
#   scripts/fuzz.sh [RUNS [TARGET ...]]     RUNS default 100000; all targets
# Each target starts from its seeds in tests/fuzz/TARGET/ (left as they are)
# and the inputs kept by earlier runs in build-fuzz/corpus/TARGET/. A crash,
# a sanitizer report, a leak, an input slower than 10 s or a finding of the
# target's own (docs/CODING.md, Tests) stops that target, leaves the input
# in build-fuzz/findings/ and makes the script fail; the others still run.
# Add such an input, once fixed, to the target's seeds: ctest replays them.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
build=${SPHTUBE_FUZZ_BUILD:-$top/build-fuzz}
runs=${1:-100000}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(csv_reader netcdf_reader scene_parser riemann_args)
bash "$top/scripts/install-deps.sh"
CC=clang-14 CXX=clang++-14 cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPHTUBE_FUZZ=ON \
  >/dev/null
nice cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

mkdir -p "$build/findings" "$build/work"
# The targets write their input to a scratch file and the readers' round
# trip fsyncs its CSV: on a tmpfs both cost nothing (3 times the inputs a
# second, measured on csv_reader).
[ -w /dev/shm ] && export TMPDIR=/dev/shm
failed=()
for target in "${targets[@]}"; do
  corpus=$build/corpus/$target
  mkdir -p "$corpus"
  log=$build/findings/$target.log
  extra=()
  # libhdf5 keeps free lists, so nearly every input looks to libFuzzer as if
  # it leaked and costs a leak check (a tenth of a second); LeakSanitizer
  # still checks at exit.
  [ "$target" = netcdf_reader ] && extra=(-detect_leaks=0)
  start=$SECONDS
  # In a directory of its own: riemann --scene may name any file.
  if (cd "$build/work" && nice "$build/bin/fuzz_$target" -runs="$runs" -timeout=10 -rss_limit_mb=2048 \
        -print_final_stats=1 -artifact_prefix="$build/findings/$target-" "${extra[@]}" \
        "$corpus" "$top/tests/fuzz/$target" </dev/null >"$log" 2>&1); then
    status="no finding"
  else
    status="FINDING (see $log)"
    failed+=("$target")
  fi
  inputs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "fuzz: $target: ${inputs:-?} inputs in $((SECONDS - start)) s, $status"
done
[ ${#failed[@]} -eq 0 ] || { echo "fuzz: findings in ${failed[*]}" >&2; exit 1; }
