#!/usr/bin/env bash
# Speed and accuracy figures for the closing notes and docs: prints, never
# asserts (these machines are noisy; the median of REPEAT runs is reported).
#   scripts/bench.sh [sod-ladder|worksheet|throughput|instructions|startup|io|threads|block-steps|all]
#   env: NS="450 900 ..." (sod-ladder), REPEAT=3, THREADS=1 (run --threads), SPHTUBE=binary,
#        INSTR_N=1800 (instructions), IO_N=1000000 (io), THREADS_N=7200 (threads)
# instructions needs valgrind; startup, io and threads GNU time (/usr/bin/time);
# block-steps /usr/bin/python3 with numpy (scripts/install-deps.sh installs it).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
sphtube=${SPHTUBE:-$top/build/bin/sphtube}
repeat=${REPEAT:-3}
threads=${THREADS:-1}  # run --threads
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# median of the numbers on stdin
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
meta() { grep "^# $1 = " "$2" | tail -n 1 | sed "s/^# $1 = //"; }
l1() { awk -F, -v f="$1" '$1 == f {print $2}' "$2"; }

# run SCENE N [set...]: median wall time of REPEAT runs; leaves the last in $tmp/out.csv
bench_run() {
  local scene=$1 n=$2; shift 2
  "$sphtube" -q init --scene "$scene" -n "$n" "$@" > "$tmp/init.csv"
  for _ in $(seq "$repeat"); do
    "$sphtube" -q run "$tmp/init.csv" --threads "$threads" > "$tmp/out.csv"
    meta wall_seconds "$tmp/out.csv"
  done | median
}

sod_ladder() {
  echo "# Sod, default scheme, L1 over the scene's window (0.1:0.9), median of $repeat runs, $threads thread(s)"
  echo "n,steps,wall_s,ns_per_particle_step,L1_rho,L1_v,L1_p,L1_u,order_rho"
  local prev=""
  for n in ${NS:-400 800 1600 3200}; do
    local wall; wall=$(bench_run sod "$n")
    "$sphtube" compare "$tmp/out.csv" --format csv > "$tmp/cmp.csv"
    local rho; rho=$(l1 rho "$tmp/cmp.csv")
    local order="-"
    [ -n "$prev" ] && order=$(awk -v a="$prev" -v b="$rho" 'BEGIN {printf "%.3f", log(a / b) / log(2)}')
    echo "$n,$(meta steps "$tmp/out.csv"),$wall,$(meta ns_per_particle_step "$tmp/out.csv"),$rho,$(l1 v "$tmp/cmp.csv"),$(l1 p "$tmp/cmp.csv"),$(l1 u "$tmp/cmp.csv"),$order"
    prev=$rho
  done
}

worksheet() {
  echo "# worksheet scene (N = 1000), L1 over -0.4 < x < 0.4, median of $repeat runs"
  local wall; wall=$(bench_run worksheet 1000)
  "$sphtube" compare "$tmp/out.csv" --format csv > "$tmp/cmp.csv"
  echo "steps,wall_s,L1_rho,L1_v,L1_p,L1_u"
  echo "$(meta steps "$tmp/out.csv"),$wall,$(l1 rho "$tmp/cmp.csv"),$(l1 v "$tmp/cmp.csv"),$(l1 p "$tmp/cmp.csv"),$(l1 u "$tmp/cmp.csv")"
}

throughput() {
  local n=${THROUGHPUT_N:-100000}
  echo "# Sod at N = $n, single thread, to t = 1e-3, median of $repeat runs"
  "$sphtube" -q init --scene sod -n "$n" > "$tmp/init.csv"
  for _ in $(seq "$repeat"); do
    "$sphtube" -q run "$tmp/init.csv" --t-end 1e-3 > "$tmp/out.csv"
    meta ns_per_particle_step "$tmp/out.csv"
  done | median | sed "s/^/ns_per_particle_step,/"
  echo "steps,$(meta steps "$tmp/out.csv")"
}

# Instructions per particle-step, counted by valgrind: the difference of
# two runs to different end times cancels start-up and I/O, and a count
# does not move with the machine's load.
instructions() {
  local n=${INSTR_N:-1800}
  command -v valgrind > /dev/null || { echo "# instructions: valgrind is not installed"; return; }
  echo "# Sod at N = $n, one thread: instructions of a run to t = 0.2 minus one to t = 0.1"
  "$sphtube" -q init --scene sod -n "$n" > "$tmp/init.csv"
  count() {
    valgrind --tool=cachegrind --cache-sim=no --cachegrind-out-file=/dev/null "$sphtube" -q run --t-end "$1" \
      "$tmp/init.csv" -o "$tmp/out-$1.csv" 2>&1 | sed -n 's/.*I *refs: *//p' | tr -d ,
  }
  local i1 i2; i1=$(count 0.1); i2=$(count 0.2)
  local s1 s2; s1=$(meta steps "$tmp/out-0.1.csv"); s2=$(meta steps "$tmp/out-0.2.csv")
  echo "instructions,steps,instructions_per_particle_step"
  echo "$((i2 - i1)),$((s2 - s1)),$(awk -v i=$((i2 - i1)) -v s=$((s2 - s1)) -v n="$n" 'BEGIN {printf "%.1f", i / (s * n)}')"
}

# cpu seconds and peak kB of a command, median of REPEAT runs: "cpu_s,peak_kb"
cpu_and_peak() {
  for _ in $(seq "$repeat"); do
    /usr/bin/time -f "%U %S %M" -o "$tmp/time" "$@" > /dev/null 2>&1
    awk '{printf "%.4f %d\n", $1 + $2, $3}' "$tmp/time"
  done | sort -g | awk '{c[NR]=$1; m[NR]=$2} END {i = int((NR + 1) / 2); print c[i] "," m[i]}'
}

# cpu milliseconds per run of a command, from 50 runs in a row (GNU time
# counts in 10 ms), median over REPEAT such batches.
cpu_ms_each() {
  for _ in $(seq "$repeat"); do
    /usr/bin/time -f "%U %S" -o "$tmp/time" sh -c 'for k in $(seq 50); do "$@" > /dev/null 2>&1; done' sh "$@"
    awk '{printf "%.2f\n", ($1 + $2) * 1000 / 50}' "$tmp/time"
  done | median
}

startup() {
  echo "# start-up: cpu ms of a command that does almost nothing (50 in a row), median of $repeat"
  "$sphtube" -q init --scene sod -n 100 > "$tmp/small.csv"
  echo "command,cpu_ms"
  echo "--version,$(cpu_ms_each "$sphtube" --version)"
  echo "run of 100 particles to t = 1e-3 from a CSV file,$(cpu_ms_each "$sphtube" -q run --t-end 1e-3 "$tmp/small.csv")"
  echo "plugins (loads every plugin),$(cpu_ms_each "$sphtube" plugins)"
}

io() {
  local n=${IO_N:-1000000}
  echo "# CSV and netCDF I/O, and a run's peak memory, at N = $n, median of $repeat runs (cpu includes init's density solve)"
  "$sphtube" -q init --scene sod -n "$n" -o "$tmp/big.csv"
  "$sphtube" -q convert "$tmp/big.csv" -o "$tmp/big.nc"
  echo "command,cpu_s,peak_kb,bytes_per_particle"
  local line convert_cpu compare_cpu to_netcdf_cpu
  for what in init run convert compare compare-stdin to-netcdf compare-netcdf; do
    case $what in
      to-netcdf) line=$(cpu_and_peak "$sphtube" -q convert "$tmp/big.csv" -o "$tmp/big2.nc"); to_netcdf_cpu=${line%%,*} ;;
      compare-netcdf) line=$(cpu_and_peak "$sphtube" -q compare "$tmp/big.nc") ;;
      init) line=$(cpu_and_peak "$sphtube" -q init --scene sod -n "$n" -o "$tmp/big2.csv") ;;
      # About 7 steps: the peak memory of a run, read, steps and write.
      run) line=$(cpu_and_peak "$sphtube" -q run --t-end 1e-6 "$tmp/big.csv" -o "$tmp/big2.csv") ;;
      convert) line=$(cpu_and_peak "$sphtube" -q convert "$tmp/big.csv" -o "$tmp/big2.csv"); convert_cpu=${line%%,*} ;;
      compare) line=$(cpu_and_peak "$sphtube" -q compare "$tmp/big.csv"); compare_cpu=${line%%,*} ;;
      compare-stdin) line=$(cpu_and_peak sh -c 'exec "$0" -q compare < "$1"' "$sphtube" "$tmp/big.csv") ;;
    esac
    echo "$what,$line,$(awk -v kb="${line#*,}" -v n="$n" 'BEGIN {printf "%.0f", kb * 1024 / n}')"
  done
  # compare is a read and little else; convert is the same read and a write.
  echo "write (convert minus compare),$(awk -v a="$convert_cpu" -v b="$compare_cpu" 'BEGIN {printf "%.4f", a - b}'),,"
  # to-netcdf is the CSV read and a netCDF write; compare-netcdf a netCDF read.
  echo "netCDF write (to-netcdf minus compare),$(awk -v a="$to_netcdf_cpu" -v b="$compare_cpu" 'BEGIN {printf "%.4f", a - b}'),,"
}

threads() {
  local n=${THREADS_N:-7200}
  echo "# Sod at N = $n to t = 0.2: wall seconds by --threads, median of $repeat runs (interleaved);"
  echo "# 2 measured: each step on one thread or both, whichever the run measures faster; 2 fixed: both always"
  "$sphtube" -q init --scene sod -n "$n" > "$tmp/init.csv"
  for _ in $(seq "$repeat"); do
    for k in 1 2 2f; do
      local fixed=()
      [ "$k" = 2f ] && fixed=(--fixed-threads)
      /usr/bin/time -f "$k %e" -a -o "$tmp/walls" "$sphtube" -q run "$tmp/init.csv" --threads "${k%f}" ${fixed[@]+"${fixed[@]}"} \
        > /dev/null
    done
  done
  local w1 w2 w2f
  w1=$(awk '$1 == "1" {print $2}' "$tmp/walls" | median)
  w2=$(awk '$1 == "2" {print $2}' "$tmp/walls" | median)
  w2f=$(awk '$1 == "2f" {print $2}' "$tmp/walls" | median)
  echo "threads,wall_s,speed_up"
  echo "1,$w1,1"
  echo "2 measured,$w2,$(awk -v a="$w1" -v b="$w2" 'BEGIN {printf "%.2f", a / b}')"
  echo "2 fixed,$w2f,$(awk -v a="$w1" -v b="$w2f" 'BEGIN {printf "%.2f", a / b}')"
}

# What individual (block) time steps could gain, before they exist: each
# scene at its defaults, 200 snapshots, through scripts/block-steps.py
# (the model, its check against the run's steps, and why it is an upper
# bound are in that script).
block_steps() {
  echo "# block time steps' particle updates against the global step's, an upper bound of the cpu gain"
  local scene t_end first=1
  for scene in sod blast-wave leblanc noh; do
    "$sphtube" -q init --scene "$scene" > "$tmp/init.csv"
    t_end=$(meta scene.t_end "$tmp/init.csv")
    "$sphtube" -q run "$tmp/init.csv" --every "$(awk -v t="$t_end" 'BEGIN {printf "%.17g", t / 200}')" --tidy \
      --no-timing -o "$tmp/$scene.csv"
    (cd "$tmp" && "$top/scripts/block-steps.py" "$scene.csv") | tail -n "+$((first ? 1 : 2))"
    first=0
  done
}

case "${1:-all}" in
  sod-ladder) sod_ladder ;;
  worksheet) worksheet ;;
  throughput) throughput ;;
  instructions) instructions ;;
  startup) startup ;;
  io) io ;;
  threads) threads ;;
  block-steps) block_steps ;;
  all) sod_ladder; echo; worksheet; echo; throughput; echo; instructions; echo; startup; echo; io; echo; threads; echo; block_steps ;;
  *) echo "usage: $0 [sod-ladder|worksheet|throughput|instructions|startup|io|threads|block-steps|all]" >&2; exit 2 ;;
esac
