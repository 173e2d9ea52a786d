#!/usr/bin/env bash
# Generates the figures in docs/ with the project's own pipeline, drawn by
# gnuplot (gnuplot-nox): docs/sod.png, the README's figure (Sod, the default
# scheme, n = 450), docs/sod-evolution.png (from t = 0, every 0.05), and one
# figure per hard scene at its built-in resolution, each against what
# `sphtube compare` measures it against (README.md, Figures):
#   scripts/readme-plot.sh [FIGURE...]      (after scripts/build.sh)
# FIGURE is sod, sod-evolution or a scene name; default all of them.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
sphtube=${SPHTUBE:-$top/build/bin/sphtube}
[ -x "$sphtube" ] || { echo "readme-plot: no $sphtube; run scripts/build.sh first" >&2; exit 1; }
figures=("$@")
[ ${#figures[@]} -eq 0 ] && figures=(sod sod-evolution blast-wave shu-osher sound-wave toro-2 leblanc)
work=$(mktemp -d)
tmp=
trap 'rm -rf "$work" ${tmp:+"$tmp"}' EXIT

for figure in "${figures[@]}"; do
  out="$top/docs/$figure.png"
  case $figure in
    sod) "$sphtube" -q init --scene sod -n 450 | "$sphtube" -q run | "$sphtube" plot-data --gnuplot ;;
    sod-evolution)
      "$sphtube" -q init --scene sod -n 450 -o "$work/init.csv"
      "$sphtube" -q run "$work/init.csv" --every 0.05 | "$sphtube" plot-data "$work/init.csv" - --gnuplot ;;
    # LeBlanc's right state (rho 1e-3, p 6.7e-11) is zero on a linear axis.
    leblanc) "$sphtube" -q init --scene leblanc | "$sphtube" -q run | "$sphtube" plot-data --gnuplot --log rho,p,u ;;
    *) "$sphtube" -q init --scene "$figure" | "$sphtube" -q run | "$sphtube" plot-data --gnuplot ;;
  esac > "$work/figure.gp"
  # Renamed into place from the same directory: never a half-written figure.
  tmp=$(mktemp "$top/docs/.$figure.png.XXXXXX")
  gnuplot "$work/figure.gp" > "$tmp"
  chmod 644 "$tmp"
  mv "$tmp" "$out"
  tmp=
  echo "readme-plot: wrote $out ($(stat -c %s "$out") bytes)" >&2
done
