#!/usr/bin/env bash
# sweep as a Slurm job array on a real, single-node Slurm (issue 13):
#   scripts/test-slurm.sh [--sweep 'SWEEP OPTIONS'] [--tables DIR] [BINARY]
# As root: installs slurm-wlm and munge if missing, starts munged,
# slurmctld and slurmd on localhost with a generated slurm.conf in a
# temporary directory, and then
#   1. submits the sweep (default: six runs, n = 200 to 6400) with the
#      sbatch lines --slurm prints (an array per request), waits, collects, and checks the table against a local sweep and GNU
#      parallel -j2 (identical but for the timing columns) and each run's
#      final particles against the local sweep's;
#   2. submits it again as one array (DIR/sweep.sbatch), kills the largest
#      task while it runs, checks that
#      --collect names it and marks it 'missing' (exit 1) with every other
#      row whole, reruns that task alone and checks the table again;
# then stops the daemons and removes the directory (--tables DIR keeps the
# local, GNU parallel and Slurm tables of step 1 there). BINARY defaults to
# build/bin/sphtube. Prints the tables' diffs and how long it took; exits 1
# on the first failed check.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
sweep_options="--n 200:6400:x2"
tables=
while [ $# -gt 1 ]; do
  case $1 in
    --sweep) sweep_options=$2 ;;
    --tables) tables=$(mkdir -p "$2" && cd "$2" && pwd) ;;
    *) break ;;
  esac
  shift 2
done
sphtube=$(readlink -f "${1:-$top/build/bin/sphtube}")
[ -x "$sphtube" ] || { echo "test-slurm: no sphtube binary at '$sphtube' (scripts/build.sh builds it)" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "test-slurm: run as root: it installs packages and starts munged and Slurm" >&2; exit 2; }
started=$SECONDS

say() { echo "test-slurm: $*" >&2; }
fail() { say "FAIL: $*"; exit 1; }

missing=()
for package in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y --no-install-recommends "${missing[@]}"
fi

work=$(mktemp -d /tmp/sphtube-slurm-XXXXXX)
chmod 755 "$work"
pids=()
stop_daemons() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  pids=()
}
cleanup() {
  local rc=$?
  if [ "$rc" -ne 0 ]; then
    for log in "$work"/*.log; do [ -f "$log" ] && { say "--- $log"; tail -n 20 "$log" >&2; }; done
  fi
  stop_daemons
  rm -rf "$work"
  exit "$rc"
}
trap cleanup EXIT

# until SECONDS_ALLOWED COMMAND...: polls COMMAND until it succeeds.
until_true() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@"; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    sleep 0.2
  done
}

# Two free TCP ports from 26817 up, for slurmctld and slurmd: a Slurm of the
# machine's own keeps its default 6817 and 6818.
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
port=26817
until port_free "$port" && port_free $((port + 1)); do port=$((port + 2)); done

# munge: a fresh key and a socket of its own.
mkdir -m 700 "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
socket=$work/munge/munge.socket
munged --foreground --force --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  --log-file="$work/munged.log" 2>>"$work/munged.log" &
pids+=($!)
until_true 10 test -S "$socket" || fail "munged did not start"

# Slurm: this machine as its one node, described by slurmd itself.
host=$(hostname -s)
node=$(slurmd -C | head -n 1)
mkdir "$work/state" "$work/spool"
export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=sphtube-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -D -i -f "$SLURM_CONF" >>"$work/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -N "$host" -f "$SLURM_CONF" >>"$work/slurmd.log" 2>&1 &
pids+=($!)
node_idle() { [ "$(sinfo -h -n "$host" -o %T 2>/dev/null)" = idle ]; }
until_true 60 node_idle || fail "the node did not come up idle: $(sinfo -h -o '%T %E' 2>&1)"
say "Slurm up on $host (ports $port, $((port + 1))) after $((SECONDS - started)) s"

untimed() { cut -d, -f1-3,6- "$1"; }
# same_tables A B: A and B identical but for the timing columns; the diff if not.
same_tables() {
  diff <(untimed "$1") <(untimed "$2") >&2 || fail "$2 differs from $1 (beyond the timing columns)"
  # The timing columns are there and are the runs' own: the tables differ in them.
  [ "$(wc -l <"$1")" -eq "$(wc -l <"$2")" ] || fail "$1 and $2 have different numbers of rows"
}
particle_rows() { grep -v '^#' "$1"; }

cd "$work"
# The local sweep, its snapshots kept, and GNU parallel's at two jobs.
# shellcheck disable=SC2086  # the sweep's options are words
"$sphtube" -q sweep $sweep_options --jobs 2 --snapshots local >local.csv
runs=$(($(wc -l <local.csv) - 1))
say "$runs runs: sphtube sweep $sweep_options"
if command -v parallel >/dev/null; then
  mkdir -p par/runs
  # shellcheck disable=SC2086
  "$sphtube" sweep $sweep_options --plan >par/plan
  parallel --will-cite -j2 -a par/plan "$sphtube" -q sweep --one {} -o 'par/runs/{#}.csv'
  "$sphtube" sweep --collect par >parallel.csv
  same_tables local.csv parallel.csv
  say "GNU parallel -j2: the table is the local one but for the timing columns"
fi

# 1. The whole sweep, submitted with the sbatch lines --slurm prints: one
# array per request (time and memory from each run's n).
# shellcheck disable=SC2086
"$sphtube" -q sweep $sweep_options --slurm one >submit
jobs=$(sed 's/^sbatch /sbatch --parsable /' submit | sh | paste -sd' ')
say "submitted $(wc -l <submit) arrays, one per distinct request (jobs $jobs):"
sed 's/^/  /' submit >&2
all_done() { [ -z "$(squeue -h 2>/dev/null)" ]; }
until_true 600 all_done || fail "the arrays did not finish: $(squeue 2>&1)"
"$sphtube" sweep --collect one >slurm.csv
same_tables local.csv slurm.csv
for snapshot in local/*.csv; do
  id=$(basename "$snapshot" .csv)
  cmp -s <(particle_rows "$snapshot") <(particle_rows "one/snapshots/$id.csv") ||
    fail "run $id: the particles of Slurm's snapshot differ from the local sweep's"
done
say "Slurm arrays $jobs: the table is the local one but for the timing columns; the particles are the same"
for table in parallel.csv slurm.csv; do
  [ -f "$table" ] || continue
  say "diff local.csv $table, timing columns (wall_seconds, ns_per_particle_step) left out:"
  diff <(untimed local.csv) <(untimed "$table") >&2 && say "  (no difference)"
  say "diff local.csv $table, whole lines: $(diff local.csv "$table" | grep -c '^>') of $runs rows differ"
done
if [ -n "$tables" ]; then
  cp local.csv slurm.csv "$tables"
  [ ! -f parallel.csv ] || cp parallel.csv "$tables"
fi

# 2. The same array again, its last (largest) task killed while it runs.
# shellcheck disable=SC2086
"$sphtube" -q sweep $sweep_options --slurm two >/dev/null
job=$(sbatch --parsable two/sweep.sbatch)
task_running() { [ "$(squeue -h -j "${job}_$runs" -o %T 2>/dev/null)" = RUNNING ]; }
until_true 120 task_running || fail "task $runs of array $job never ran"
scancel "${job}_$runs"
array_done() { [ -z "$(squeue -h -j "$job" 2>/dev/null)" ]; }
until_true 300 array_done || fail "array $job did not finish"
killed=$(sed -n "${runs}p" two/plan | cut -d' ' -f1)
set +e
"$sphtube" sweep --collect two >gap.csv 2>gap.err
status=$?
set -e
[ "$status" -eq 1 ] || fail "--collect of an array with a killed task exited $status, not 1"
grep -qF "run $killed (plan line $runs): no result in two/runs" gap.err || fail "--collect did not name run $killed: $(cat gap.err)"
grep -qF "two/logs/$runs.err" gap.err || fail "--collect did not quote the task's log: $(cat gap.err)"
grep -q ",missing\$" gap.csv || fail "the table does not mark run $killed"
[ "$(grep -c ',missing$' gap.csv)" -eq 1 ] || fail "more than the killed run is missing"
diff <(untimed local.csv | grep -v "^${killed%-n*},${killed##*-n},") <(untimed gap.csv | grep -v ',missing$') >&2 ||
  fail "a run other than the killed one changed"
say "killed task $runs ($killed): --collect says"
sed 's/^/  /' gap.err >&2
job=$(sbatch --parsable --wait --array="$runs" two/sweep.sbatch) || fail "the rerun of task $runs failed"
"$sphtube" sweep --collect two >whole.csv
same_tables local.csv whole.csv
say "task $runs rerun alone (array $job): the table is whole and the local one but for the timing columns"

stop_daemons
say "passed in $((SECONDS - started)) s"
