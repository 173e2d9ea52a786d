#!/usr/bin/env bash
# The per-scene scheme table of docs/ACCURACY.md ("Scheme per scene"): for
# every built-in problem (the sod-* scheme variants and the worksheet left
# out), each scheme variant below at the scene's own n and twice it, through
# one `sphtube sweep` per scene; then the variant of least L1(rho) at 2n
# among those that ran at both, chosen if it is 5% or more below the
# scene's own scheme. Prints markdown, never asserts.
#   scripts/scheme-choice.sh [SCENE ...]     (default: every problem)
# A variant sets its terms over the scene's own (`scene` is what a user of
# the built-in scene gets); the others name every term they switch on or
# off, so that each is the same scheme on every scene. Runs share the cores (--jobs 2): compare the
# ns per particle-step within a table only.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
sphtube=${SPHTUBE:-$top/build/bin/sphtube}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# shellcheck source=scripts/sweep-table.sh
. "$top/scripts/sweep-table.sh"

variants=(
  "scene"
  "cd:viscosity.form=monaghan97,viscosity.switch=cullen-dehnen,viscosity.reconstruction=none,conductivity.form=none"
  "cond:viscosity.reconstruction=none,conductivity.form=price08"
  "cd+cond:viscosity.form=monaghan97,viscosity.switch=cullen-dehnen,viscosity.reconstruction=none,conductivity.form=price08"
  "gsph-hllc:sph.force=gsph,viscosity.form=none,viscosity.switch=none,viscosity.reconstruction=none,conductivity.form=none,sph.riemann=hllc,sph.reconstruction=second"
  "recon:viscosity.form=monaghan97,viscosity.reconstruction=linear,conductivity.form=none"
  "recon+cond:viscosity.form=monaghan97,viscosity.reconstruction=linear,conductivity.form=price08"
  "pe:sph.force=pressure-energy,viscosity.form=monaghan97,viscosity.switch=none,viscosity.reconstruction=none,conductivity.form=none"
  "pe+cond:sph.force=pressure-energy,viscosity.form=monaghan97,viscosity.switch=none,viscosity.reconstruction=none,conductivity.form=price08"
)
variant_args=()
for v in "${variants[@]}"; do variant_args+=(--variant "$v"); done

if [ $# -gt 0 ]; then
  scenes=("$@")
else
  mapfile -t scenes < <("$sphtube" init --list | awk '$1 != "worksheet" && $1 !~ /^sod-/ {print $1}')
fi

# What the tables show of each run, tab-separated, "-" where empty.
shown="variant n ns_per_particle_step L1_rho L1_spatial_rho L1_p order_rho contact_p contact_u head_rho"
shown+=" collision_rho wall_rho status"

summary=$tmp/summary.md
echo "| scene | n | scene L1 rho | least L1 rho | its L1 / scene's | chosen | chosen blip | scene blip | chosen ns / scene ns |" > "$summary"
echo "|---|---|---|---|---|---|---|---|---|" >> "$summary"
for scene in "${scenes[@]}"; do
  n=$(scene_n "$scene")
  echo "scheme-choice: $scene at $n,$((2 * n))" >&2
  "$sphtube" -q sweep --scene "$scene" --n "$n,$((2 * n))" "${variant_args[@]}" > "$tmp/$scene.csv" || true
  columns "$shown" '\t' - < "$tmp/$scene.csv" > "$tmp/$scene.tsv"
  echo "### $scene"
  echo
  echo "| variant | n | ns/ps | L1 rho | L1 rho spatial | L1 p | order rho | blip p | spike u | head rho | collision rho | wall rho | status |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  awk -F'\t' '{ printf "|"; for (i = 1; i <= NF; ++i) {
      v = $i; if (i >= 3 && i <= 12 && v != "-") v = sprintf(i == 7 ? "%.2f" : "%.3g", v); printf " %s |", v }
    printf "\n" }' "$tmp/$scene.tsv"
  echo
  # The variant of least L1(rho) at 2n among those that ran at both n;
  # chosen when it is at least 5% below the scene's own (a change of
  # scheme must pay for itself), else the scene's own stays.
  awk -F'\t' -v scene="$scene" -v n2="$((2 * n))" '
    function g(v) { return v == "-" ? v : sprintf("%.3g", v) }
    $13 != "ok" { bad[$1] = 1 }
    $2 == n2 { l1[$1] = $4; blip[$1] = $8; ns[$1] = $3 }
    END {
      best = ""
      for (v in l1) if (!(v in bad) && l1[v] != "-" && (best == "" || l1[v] + 0 < l1[best] + 0)) best = v
      if (best == "" || !("scene" in l1) || ("scene" in bad)) { printf "| %s | %s | - | - | - | - | - | - | - |\n", scene, n2; exit }
      chosen = l1[best] < 0.95 * l1["scene"] ? best : "scene"
      printf "| %s | %s | %.3e | %s | %.2f | %s | %s | %s | %.2f |\n", scene, n2, l1["scene"], best,
        l1[best] / l1["scene"], chosen, g(blip[chosen]), g(blip["scene"]), ns[chosen] / ns["scene"] }' "$tmp/$scene.tsv" >> "$summary"
done
echo "### Summary: the least L1(rho) at 2n, and the choice"
echo
cat "$summary"
