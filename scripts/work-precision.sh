#!/usr/bin/env bash
# A report table for the work-precision diagram: Sod (or SCENE) at a few
# particle counts through init | run | compare, one row per run, in the
# format `sphtube plot-data` reads (`sphtube sweep` writes these columns and more):
#   variant,n,steps,wall_seconds,ns_per_particle_step,L1_rho,L1_v,L1_p,L1_u
#   scripts/work-precision.sh [SCENE [N...]] | sphtube plot-data --gnuplot | gnuplot > wp.png
# VARIANT names the curve (default: the scene); extra `init --set` options go
# in SET, e.g. SET='--set viscosity.alpha=0.5'.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
sphtube=${SPHTUBE:-$top/build/bin/sphtube}
scene=${1:-sod}
[ $# -gt 0 ] && shift
ns=("$@")
[ ${#ns[@]} -eq 0 ] && ns=(100 200 400 800 1600)
variant=${VARIANT:-$scene}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

meta() { grep "^# $1 = " "$2" | tail -n 1 | sed "s/^# $1 = //"; }
l1() { awk -F, -v f="$1" '$1 == f {print $2}' "$2"; }

echo "variant,n,steps,wall_seconds,ns_per_particle_step,L1_rho,L1_v,L1_p,L1_u"
for n in "${ns[@]}"; do
  # shellcheck disable=SC2086  # SET holds several words on purpose
  "$sphtube" -q init --scene "$scene" -n "$n" ${SET:-} | "$sphtube" -q run > "$tmp/run.csv"
  "$sphtube" compare "$tmp/run.csv" --format csv > "$tmp/cmp.csv"
  echo "$variant,$(meta particles "$tmp/run.csv"),$(meta steps "$tmp/run.csv"),$(meta wall_seconds "$tmp/run.csv"),$(meta ns_per_particle_step "$tmp/run.csv"),$(l1 rho "$tmp/cmp.csv"),$(l1 v "$tmp/cmp.csv"),$(l1 p "$tmp/cmp.csv"),$(l1 u "$tmp/cmp.csv")"
done
