#!/usr/bin/env bash
# The numbers the manual pages quote, measured with the commands the pages
# show and written into them, so that a page never quotes a stale value:
#   scripts/man-numbers.sh [--check] [BINARY]
# Without --check the pages under man/ are rewritten; with it nothing is
# written and the script exits 1 naming each page whose number is not the
# measured one (the man_numbers test). BINARY defaults to build/bin/sphtube.
# Runs are single-threaded, so the numbers are the same on every machine
# that builds the same code.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
check=false
if [ "${1:-}" = "--check" ]; then
  check=true
  shift
fi
sphtube=${1:-$top/build/bin/sphtube}
failures=0

# 2.9412e-03 -> 2.94e\-3: three significant digits, troff's minus.
troff_number() { printf '%.2e' "$1" | sed -e 's/e\([-+]\)0*\([0-9]\)/e\1\2/' -e 's/e+/e/' -e 's/-/\\-/g'; }

# quote PAGE PREFIX VALUE: the number after PREFIX in PAGE becomes VALUE
# (perl's \Q quotes PREFIX's parentheses).
quote() {
  local page=$top/man/$1 current
  export PREFIX=$2 VALUE=$3
  current=$(perl -ne 'print "$1\n" if /\Q$ENV{PREFIX}\E([0-9.]+e\\-[0-9]+)/' "$page" | head -n 1)
  if [ -z "$current" ]; then
    echo "man-numbers: $1 has no '$PREFIX<number>'" >&2
    failures=$((failures + 1))
  elif [ "$current" != "$VALUE" ]; then
    if $check; then
      echo "man-numbers: $1 quotes $PREFIX$current, measured $VALUE (run scripts/man-numbers.sh)" >&2
      failures=$((failures + 1))
    else
      perl -pi -e 's/(\Q$ENV{PREFIX}\E)[0-9.]+e\\-[0-9]+/$1$ENV{VALUE}/' "$page"
      echo "man-numbers: $1: $current -> $VALUE"
    fi
  fi
}

# sphtube-compare(1), EXAMPLES: the default Sod run, as the page runs it.
l1_rho=$("$sphtube" init | "$sphtube" -q run | "$sphtube" compare --format csv | awk -F, '$1 == "rho" {print $2}')
quote sphtube-compare.1 "the default Sod run gives L1(rho) = " "$(troff_number "$l1_rho")"

# sphtube-compare(1), DESCRIPTION and CONTACT METRICS: the spatial and
# particle means at n = 800, the contact metrics of the default run
# (the columns of 'compare --format csv': 2 L1, 5 L1_spatial, 6 contact,
# 8 head).
at800=$("$sphtube" init -n 800 | "$sphtube" -q run | "$sphtube" compare --format csv)
cell() { awk -F, -v row="$2" -v col="$3" '$1 == row {v = $col; sub(/^-/, "", v); print v}' <<< "$1"; }
quote sphtube-compare.1 "gives a spatial mean of rho's error of " "$(troff_number "$(cell "$at800" rho 5)")"
quote sphtube-compare.1 "and a particle mean of " "$(troff_number "$(cell "$at800" rho 2)")"
at450=$("$sphtube" init | "$sphtube" -q run | "$sphtube" compare --format csv)
quote sphtube-compare.1 "a pressure blip of " "$(troff_number "$(cell "$at450" p 6)")"
quote sphtube-compare.1 "a u spike of " "$(troff_number "$(cell "$at450" u 6)")"
quote sphtube-compare.1 "an overshoot ahead of the head of " "$(troff_number "$(cell "$at450" rho 8)")"
quote sphtube-compare.1 "and a v dip of \\-" "$(troff_number "$(cell "$at450" v 8)")"

[ "$failures" -eq 0 ]
