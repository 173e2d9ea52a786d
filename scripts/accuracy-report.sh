#!/usr/bin/env bash
# Writes docs/ACCURACY.md (and docs/sod-work-precision.png): for every
# built-in scene, L1 of rho, v, p, u against its exact or reference solution
# at three resolutions (half, once and twice the scene's own n) with the
# observed orders, for the scene's own scheme and for the worksheet's scheme;
# and the work-precision diagram of Sod. Prints, never asserts.
#   scripts/accuracy-report.sh [OUTDIR]   (default: docs/)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
sphtube=${SPHTUBE:-$top/build/bin/sphtube}
out=${1:-$top/docs}
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# shellcheck source=scripts/sweep-table.sh
. "$top/scripts/sweep-table.sh"

# The worksheet's scheme on any scene (its frozen ends and equal spacing are
# the problem's, not the scheme's, and stay the scene's own).
worksheet="worksheet:sph.force=standard,sph.kernel=m4,sph.h=fixed,sph.eta=5,viscosity.form=worksheet,viscosity.alpha=1"
worksheet+=",viscosity.beta=1,viscosity.switch=none,viscosity.reconstruction=none,conductivity.form=none,time.courant=0.3,time.courant_speed=sound,time.force=0"

scenes=$("$sphtube" init --list | awk '{print $1}')
{
  echo "# Accuracy of sphtube's schemes"
  echo
  echo "Made by \`scripts/accuracy-report.sh\` with sphtube $("$sphtube" --version | awk '{print $2}') on"
  echo "$(date -u +%Y-%m-%d) ($(nproc) cores; wall times of runs sharing the cores). For each built-in"
  echo "scene: L1 of rho, v, p, u as \`sphtube compare\` defines it (the scene's default window),"
  echo "against the exact Riemann solution, the linear wave (\`sound-wave\`) or sphtube's own"
  echo "converged reference (\`blast-wave\`, \`shu-osher\`), at half, once and twice the scene's n,"
  echo "with the observed order log(L1(n/2) / L1(n)) / log 2. \`scene\` is the scene's own scheme"
  echo "(the default unless its comments say why not); \`worksheet\` is the course worksheet's"
  echo "scheme (fixed h = 5 dx, Monaghan & Gingold viscosity, dt = 0.3 h / max cs) on the same"
  echo "problem. Each table comes from one command:"
  echo
  echo "    sphtube sweep --scene NAME --n N/2,N,2N --variant scene --variant '$worksheet'"
  echo
} > "$tmp/report.md"

for scene in $scenes; do
  n=$(scene_n "$scene")
  ladder="$((n / 2)),$n,$((2 * n))"
  echo "accuracy-report: $scene at $ladder" >&2
  "$sphtube" -q sweep --scene "$scene" --n "$ladder" --variant scene --variant "$worksheet" > "$tmp/$scene.csv"
  {
    echo "## $scene"
    echo
    echo "| scheme | n | steps | wall s | L1 rho | L1 v | L1 p | L1 u | order rho | order v | order p | order u | status |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    # By column name: sweep's table grows columns (the spatial means and
    # contact metrics sit between the norms and the orders).
    awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
      {
        printf "| %s | %s | %s | %.3g |", $c["variant"], $c["n"], $c["steps"], $c["wall_seconds"]
        split("rho v p u", f, " ")
        for (k = 1; k <= 4; ++k) { v = $c["L1_" f[k]]; printf (v == "" ? " - |" : " %.3e |"), v }
        for (k = 1; k <= 4; ++k) { v = $c["order_" f[k]]; printf (v == "" ? " - |" : " %.2f |"), v }
        printf " %s |\n", $c["status"] }' "$tmp/$scene.csv"
    echo
  } >> "$tmp/report.md"
done

"$sphtube" -q sweep --scene sod --n 450,900,1800,3600,7200 --variant scene --variant "$worksheet" --jobs 1 --repeat 3 > "$tmp/sod-wp.csv"
"$sphtube" plot-data --gnuplot "$tmp/sod-wp.csv" | gnuplot > "$tmp/sod-work-precision.png"
{
  echo "## Work precision: Sod"
  echo
  echo "L1 error against particle count and wall time, one run at a time (\`--jobs 1\`), the fastest"
  echo "of three (\`--repeat 3\`, as the issue's reference codes were timed):"
  echo
  echo "    sphtube sweep --scene sod --n 450,900,1800,3600,7200 --variant scene --variant '$worksheet' --jobs 1 --repeat 3 |"
  echo "      sphtube plot-data --gnuplot | gnuplot > docs/sod-work-precision.png"
  echo
  echo "![Sod work-precision diagram](sod-work-precision.png)"
  echo
  echo "| scheme | n | steps | wall s | ns per particle-step | L1 rho | order rho |"
  echo "|---|---|---|---|---|---|---|"
  columns "variant n steps wall_seconds ns_per_particle_step L1_rho order_rho" < "$tmp/sod-wp.csv" |
    awk -F, '{printf "| %s | %s | %s | %.3g | %.0f | %.3e | %s |\n", $1, $2, $3, $4, $5, $6, ($7 == "" ? "-" : sprintf("%.2f", $7))}'
} >> "$tmp/report.md"
# Godunov SPH (sph.force = gsph) against the standard force: Sod at three
# resolutions with each solver and order, and the hard scenes at their n.
gsph="sph.force=gsph,viscosity.form=none,viscosity.reconstruction=none,conductivity.form=none"
gsph_variants=(--variant standard:sph.force=standard
  --variant "gsph-exact-second:$gsph,sph.riemann=exact,sph.reconstruction=second"
  --variant "gsph-exact-first:$gsph,sph.riemann=exact,sph.reconstruction=first"
  --variant "gsph-hllc-second:$gsph,sph.riemann=hllc,sph.reconstruction=second"
  --variant "gsph-hllc-first:$gsph,sph.riemann=hllc,sph.reconstruction=first"
  --variant "gsph-exact-second-eta0.9:$gsph,sph.riemann=exact,sph.reconstruction=second,sph.eta=0.9")
"$sphtube" sweep --scene sod --n 450,900,1800 "${gsph_variants[@]}" --jobs 1 --repeat 3 > "$tmp/sod-gsph.csv"
{
  echo
  echo "## Godunov SPH: Sod"
  echo
  echo "\`sph.force = gsph\` (lib/include/sphtube/terms/godunov_force.hpp) with each Riemann solver"
  echo "and reconstruction, against the standard force (sod's scheme), the rest of the scheme sod's"
  echo "(M4, eta 1.1, courant 0.6); the last variant is gsph with eta 0.9. One run at a time, the"
  echo "fastest of three (wall times depend on what else the cores run; compare schemes within one"
  echo "table):"
  echo
  echo "    sphtube sweep --scene sod --n 450,900,1800 --jobs 1 --repeat 3 --variant standard:sph.force=standard \\"
  echo "      --variant 'gsph-exact-second:$gsph,sph.riemann=exact,sph.reconstruction=second' ..."
  echo
  echo "| scheme | n | steps | wall s | ns per particle-step | L1 rho | L1 v | L1 p | L1 u | order rho |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  columns "variant n steps wall_seconds ns_per_particle_step L1_rho L1_v L1_p L1_u order_rho" < "$tmp/sod-gsph.csv" |
    awk -F, '{printf "| %s | %s | %s | %.3g | %.0f | %.3e | %.3e | %.3e | %.3e | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8, $9, ($10 == "" ? "-" : sprintf("%.2f", $10))}'
  echo
  echo "Instructions per particle-step (valgrind --tool=cachegrind --cache-sim=no on \`sphtube -q run"
  echo "--t-end T\` of Sod at n = 1800, the difference between T = 0.2 and T = 0.1 over the steps"
  echo "between them times n; measured 2026-12-18, not rerun by this script): standard 1042, gsph"
  echo "exact second 6692, exact first 6848, hllc second 1384, hllc first 1219. The exact solver's"
  echo "Newton iteration (pow, log, expm1 per pass) is most of the cost; HLLC adds a third to the"
  echo "standard scheme's instructions, but its divisions and square roots cost more time than that."
  echo
  echo "## Godunov SPH: the hard scenes"
  echo
  echo "Each hard built-in scene at its own n with gsph (second order), exact and HLLC star states,"
  echo "against the scene's own scheme; \`tests/regression/test_gsph.cpp\` runs them at small n with"
  echo "both solvers and orders and checks conservation."
  echo
  echo "| scene | n | scene's scheme L1 rho | gsph exact L1 rho | gsph hllc L1 rho | status |"
  echo "|---|---|---|---|---|---|"
  for scene in blast-wave leblanc noh vacuum vacuum-generation sjogreen peak toro-1 toro-2 toro-3 toro-4 toro-5 shu-osher; do
    n=$(scene_n "$scene")
    "$sphtube" sweep --scene "$scene" --n "$n" --variant scene --variant "gsph-exact:$gsph,sph.riemann=exact" \
      --variant "gsph-hllc:$gsph,sph.riemann=hllc" | columns "variant L1_rho status" |
      awk -F, -v scene="$scene" -v n="$n" '{l1[NR] = ($2 == "" ? "-" : sprintf("%.3e", $2)); st = st ($3 == "ok" ? "" : $1 ": " $3 " ")}
        END {printf "| %s | %s | %s | %s | %s | %s |\n", scene, n, l1[1], l1[2], l1[3], (st == "" ? "ok" : st)}'
  done
  echo
  echo "Measured 2026-12-18: with sod's kernel and eta, gsph's L1(rho) on Sod is 1.4-1.6 (second order)"
  echo "and 1.9 to 2.6 (first order) times the standard force's, at order 0.92 (0.77) against 1.00; with"
  echo "eta 0.9 (fewer neighbours, so less of the pair's dissipation) second order comes within 0.3% to"
  echo "8% of it. HLLC gives the exact solver's L1 to 1-2% at a fifth of its time. On the hard scenes"
  echo "gsph survives everywhere and wins where the standard scheme's viscosity heats a wall or a"
  echo "collision (noh 3.0e-2 against 4.4e-2) and on shu-osher, and loses 1.07 to 2.2 times elsewhere"
  echo "(vacuum, toro-2, vacuum-generation, blast-wave the most), each at the scene's own eta."
} >> "$tmp/report.md"
# Reconstructed dissipation (viscosity.reconstruction = linear) against the
# default: Sod's ladder with the contact metrics, and the hard scenes.
recon="viscosity.reconstruction=linear"
recon_variants=(--variant default:viscosity.reconstruction=none --variant conductivity:conductivity.form=price08
  --variant "recon:$recon" --variant "recon-cond:$recon,conductivity.form=price08"
  --variant "recon-cond-cd:$recon,conductivity.form=price08,viscosity.switch=cullen-dehnen")
"$sphtube" -q sweep --scene sod --n 450,800,900,1800 "${recon_variants[@]}" --jobs 2 > "$tmp/sod-recon.csv"
{
  echo
  cat <<'TEXT'
## Reconstructed dissipation: Sod

`viscosity.reconstruction = linear` (lib/include/sphtube/terms/reconstructed_dissipation.hpp):
the Monaghan (1997) viscosity and, where it is on, the Price (2008) conductivity act on the
jump between the pair's v and u reconstructed linearly to its midpoint with van Leer limited
slopes (Frontiere, Raskin & Owen 2017; Rosswog 2020, MAGMA2, in the variant the header
states), instead of the jump between the two particles. The rest of the scheme is sod's (M4,
eta 1.1, courant 0.6, alpha 1). `recon-cond-cd` adds the Cullen & Dehnen switch
(alpha_min 0.1). The blip, u spike, plateau and head columns are `compare`'s contact metrics
(CONTACT METRICS in `sphtube-compare(1)`); `L1 rho spatial` is the spatial mean, as a grid code
measures L1.

    sphtube sweep --scene sod --n 450,800,900,1800 --jobs 2 \
      --variant default:viscosity.reconstruction=none --variant conductivity:conductivity.form=price08 \
      --variant recon:viscosity.reconstruction=linear \
      --variant recon-cond:viscosity.reconstruction=linear,conductivity.form=price08 \
      --variant recon-cond-cd:viscosity.reconstruction=linear,conductivity.form=price08,viscosity.switch=cullen-dehnen

| scheme | n | steps | L1 rho | L1 rho spatial | blip p | u spike | plateau v | head rho | head v | order rho |
|---|---|---|---|---|---|---|---|---|---|---|
TEXT
  columns "variant n steps L1_rho L1_spatial_rho contact_p contact_u plateau_v head_rho head_v order_rho" \
    < "$tmp/sod-recon.csv" | awk -F, '{printf "| %s | %s | %s |", $1, $2, $3
      for (i = 4; i <= 5; ++i) printf ($i == "" ? " - |" : " %.3e |"), $i
      for (i = 6; i <= 10; ++i) printf ($i == "" ? " - |" : " %.4f |"), $i
      printf ($11 == "" ? " - |\n" : " %.2f |\n"), $11 }'
  cat <<'TEXT'

Instructions per particle-step (valgrind --tool=cachegrind --cache-sim=no on `sphtube -q run
--t-end T` of Sod at n = 1800, the difference between T = 0.2 and T = 0.1 over the steps
between them times n, as `scripts/bench.sh instructions`; measured 2026-12-18): default 966,
conductivity 1021, recon 1248 (29% more than the default: two limited slopes per particle, and
per pair van Leer's limiter and the close-pair test), recon-cond 1491 (46% more than the plain
conductivity).

Measured 2026-12-18. Where the flow is smooth the reconstructed viscosity does what it is for:
on the sound wave (n = 100, one period) the plain viscosity takes 10.5% of the wave's kinetic
energy and the reconstructed 0.054%, 190 times less (`tests/regression/test_reconstructed.cpp`).
On Sod it changes little, and not towards the issue's targets:
- L1(rho) as a particle mean rises 5-7% (7.85e-4 against 7.31e-4 at n = 1800); as a spatial
  mean it falls 5-7% (1.96e-3 against 2.07e-3 at n = 800; 8.58e-4 against 9.10e-4 at 1800).
  Order 0.99 against 1.01. The target, a spatial L1 of 9.8e-4 at n = 800, is not met (1.96e-3;
  2.25e-3 with conductivity).
- The pressure blip at the contact stays at 10% of p* without conductivity (the viscosity does
  not act on a contact: there is no velocity jump there). With the conductivity reconstructed
  too the blip is 2.7% at n = 1800, shrinking slowly (3.9%, 3.4%, 3.3%, 2.7%), against 1.0% with
  the plain conductivity: the contact, smeared over a few particles, is linear enough across
  some pairs that the reconstruction takes part of the conductivity away there too. Target (<= 2% at 1800) not met by the reconstructed variants; the plain
  conductivity meets it.
- The u spike goes from 7.1% to 6.6%, and to 0 with conductivity (target <= 2%: met with
  conductivity, plain or reconstructed).
- The rarefaction-head overshoot grows, 1.5% against 1.1% at n = 1800, and the post-shock
  oscillation of v doubles (0.56% against 0.24%), presumably the start-up noise of the initial
  jump, which the plain viscosity damps more. Target (<= 0.5%) not met by any variant.
- With the Cullen & Dehnen switch on top, L1 is worse still (1.30e-3 at 1800, order 0.82): the
  two each take dissipation away.

## Reconstructed dissipation: the hard scenes

Each hard built-in scene at its own n, the plain viscosity (sod's scheme) against the same
with `viscosity.reconstruction = linear`, without and with `conductivity.form = price08`;
`tests/regression/test_reconstructed.cpp` runs them at small n and checks conservation.

    sphtube sweep --scene NAME --n N --jobs 2 \
      --variant plain:viscosity.reconstruction=none,conductivity.form=none \
      --variant recon:viscosity.reconstruction=linear,conductivity.form=none \
      --variant recon-cond:viscosity.reconstruction=linear,conductivity.form=price08

| scene | n | plain L1 rho | recon L1 rho | recon-cond L1 rho | collision / wall rho: plain, recon, recon-cond | status |
|---|---|---|---|---|---|---|
TEXT
  for scene in vacuum vacuum-generation noh leblanc blast-wave toro-3 peak sjogreen; do
    n=$(scene_n "$scene")
    "$sphtube" -q sweep --scene "$scene" --n "$n" --jobs 2 --variant plain:viscosity.reconstruction=none,conductivity.form=none \
      --variant "recon:$recon,conductivity.form=none" --variant "recon-cond:$recon,conductivity.form=price08" |
      columns "L1_rho collision_rho wall_rho status" |
      awk -F, -v scene="$scene" -v n="$n" '{l1[NR] = sprintf("%.3e", $1); c[NR] = ($2 != "" ? $2 : ($3 != "" ? $3 : "-"))
          if (c[NR] != "-") c[NR] = sprintf("%.4g", c[NR]); st = st ($4 == "ok" ? "" : $4 " ")}
        END {printf "| %s | %s | %s | %s | %s | %s, %s, %s | %s |\n", scene, n, l1[1], l1[2], l1[3], c[1], c[2], c[3],
                    (st == "" ? "ok" : st)}'
  done
  cat <<'TEXT'

Every run reaches t_end. The reconstruction helps where the plain viscosity heats a collision
(noh: L1 3.0e-2 against 4.4e-2, the density at the collision point 33% low instead of 36%, and
15% low with the conductivity), is even on toro-3, and is 6-33% worse in L1 elsewhere (vacuum
and vacuum-generation the most). With the conductivity the contact blip falls on noh (31% to
1.8%), toro-3 (76% to 9.9%) and peak (97% to 44%), less on leblanc (67% to 57%), at the price
of L1 on blast-wave (1.9 times), toro-3 (1.6) and peak (1.3).
TEXT
} >> "$tmp/report.md"
# Pressure-energy SPH: Sod, and contacts of density ratio 1000 between
# equally spaced particles, at rest and advected.
pe="sph.force=pressure-energy"
"$sphtube" -q sweep --scene sod --n 450,900,1800,3600 --jobs 2 --variant default:viscosity.reconstruction=none \
  --variant conductivity:conductivity.form=price08 --variant "pe:$pe" --variant "pe-cond:$pe,conductivity.form=price08" \
  > "$tmp/sod-pe.csv"
contact=(--set left.rho=1000 --set particles.placement=equal-spacing)
"$sphtube" -q sweep --scene stationary-contact --n 300,600,1200 --jobs 2 "${contact[@]}" --set scene.t_end=0.5 \
  --variant standard:sph.force=standard --variant "pe:$pe" > "$tmp/contact-rest.csv"
"$sphtube" -q sweep --scene stationary-contact --n 300,600,1200 --jobs 2 "${contact[@]}" --set scene.t_end=0.04 \
  --set left.v=0.5 --set right.v=0.5 --variant standard:sph.force=standard --variant "pe:$pe" > "$tmp/contact-moving.csv"
pe_table() {
  echo "| scheme | n | steps | L1 rho | L1 rho spatial | L1 v | blip p | u spike | head rho | order rho |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  columns "variant n steps L1_rho L1_spatial_rho L1_v contact_p contact_u head_rho order_rho" < "$1" |
    awk -F, '{printf "| %s | %s | %s |", $1, $2, $3
      for (i = 4; i <= 6; ++i) printf ($i == "" ? " - |" : " %.3e |"), $i
      for (i = 7; i <= 8; ++i) printf ($i == "" ? " - |" : " %.2e |"), $i
      printf ($9 == "" ? " - |" : " %.4f |"), $9
      printf ($10 == "" ? " - |\n" : " %.2f |\n"), $10 }'
}
{
  echo
  cat <<'TEXT'
## Pressure-energy SPH: contacts

`sph.force = pressure-energy` (lib/include/sphtube/terms/pressure_energy_force.hpp): the
volume of a particle from the smoothed pressure Pbar = (gamma-1) sum m u W instead of the
density (Saitoh & Makino 2013; Hopkins 2013), Hopkins's force and heating with his grad-h
terms, h from the number density, and the scene's viscosity and conductivity as with the
standard force. A snapshot's p is Pbar. Sod at sod's scheme otherwise:

    sphtube sweep --scene sod --n 450,900,1800,3600 --jobs 2 --variant default:viscosity.reconstruction=none \
      --variant conductivity:conductivity.form=price08 --variant pe:sph.force=pressure-energy \
      --variant pe-cond:sph.force=pressure-energy,conductivity.form=price08

TEXT
  pe_table "$tmp/sod-pe.csv"
  cat <<'TEXT'

A contact of density ratio 1000 (stationary-contact with left.rho = 1000, p = 1) between
equally spaced particles (`particles.placement = equal-spacing`: 1000 times the mass on the
left), at rest to t = 0.5:

    sphtube sweep --scene stationary-contact --n 300,600,1200 --jobs 2 --set left.rho=1000 \
      --set particles.placement=equal-spacing --set scene.t_end=0.5 \
      --variant standard:sph.force=standard --variant pe:sph.force=pressure-energy

TEXT
  pe_table "$tmp/contact-rest.csv"
  cat <<'TEXT'

The same contact advected, v = 0.5 on both sides, to t = 0.04, with `--set left.v=0.5
--set right.v=0.5 --set scene.t_end=0.04` (the contact moves 0.02). L1(v) is the wave from
the right wall, into which the gas runs, reaching x = 0.85 by then: with pressure-energy no
particle between x = 0.05 and 0.85 moves by more than 1e-6 from v = 0.5 (n = 300).

TEXT
  pe_table "$tmp/contact-moving.csv"
  cat <<'TEXT'

Measured 2026-12-18. Between equally spaced particles the pressure-energy force keeps the
contact in pressure equilibrium to round-off, at rest and advected (v and p errors of 1e-13;
`tests/regression/test_pressure_energy.cpp` checks 1e-9), where the standard force keeps a
blip of 80% of p and spurious velocities; what is left of L1(rho) is the summation density's
smoothing of the jump over 2 h, order 1. It needs h from the number density: with h from the
mass density (eta m / rho), h shrinks on the light side and the blip is 7.7% (measured at rest,
n = 300 to 1200). With equal masses the two h are the same.
On Sod the pressure-energy blip is 1.5% of p* at every n (it is made at the start, when Pbar
smooths the initial jump in p), the u spike 5.5%, and L1(rho) 11% above the standard force's;
with the conductivity the blip shrinks with n (0.8% to 0.3%) and the u spike is 0, at 32% more
L1(rho). Sod's scheme stays the standard force (its L1 is lower). Cost (valgrind
--tool=cachegrind --cache-sim=no, Sod at n = 1800, T = 0.2 minus T = 0.1, as above): 1351
instructions per particle-step (1508 while the mass density at the number density's h was a
sum of its own) against the standard force's 966, for two neighbour scans per particle instead
of about one (h by number with the mass density in the same scan, then Pbar).
The scheme choice below takes it for lax and stationary-contact.

## Smoothing the initial jump: Sod

Sod's blip is made at t = 0, so a start that smooths the jump was measured as a cure:
`particles.jump_width = W` gives rho, v and p a Fermi profile W mean spacings wide. `compare`
of the t = 0.2 output (spatial L1 of rho; the contact metrics as `compare` reports them),
2026-12-18:

    sphtube init --scene sod -n N --set particles.jump_width=W [--set sph.force=pressure-energy] | sphtube run | sphtube compare

| n | W | force | L1(rho), spatial | blip | u spike | head overshoot |
|---|---|---|---|---|---|---|
| 1800 | 0 | standard | 9.10e-4 | 10.1% | 7.1% | 1.09% |
| 1800 | 0.5 | standard | 1.36e-3 | 4.4% | 2.6% | 0.25% |
| 1800 | 1 | standard | 2.24e-3 | 2.3% | 0 | 0.06% |
| 1800 | 2 | standard | 4.05e-3 | 0.74% | 0 | 0 |
| 1800 | 0 | pressure-energy | 9.62e-4 | 1.5% | 5.5% | 1.25% |
| 1800 | 0.5 | pressure-energy | 1.36e-3 | 0.98% | 1.9% | 0.31% |
| 1800 | 1 | pressure-energy | 2.25e-3 | 0.68% | 0 | 0.11% |
| 800 | 0 | standard | 2.07e-3 | 10.1% | 7.1% | 1.64% |
| 800 | 1 | standard | 5.03e-3 | 2.3% | 0 | 0.01% |

The blip, the u spike and the rarefaction head's overshoot go, but L1(rho) grows 1.5 times at
half a spacing and 2.5 times at one: a contact smoothed at the start never steepens again, and
that costs more than the flaws did. Smoothing only p and v, with rho left sharp (measured with
a temporary change to init, widths 0.5 to 4 at n = 800 and 1800), was worse: blip 58-81% with
the standard force and 19-44% with pressure-energy. No start-up treatment gives a blip of 2%
at no cost in L1; every scene keeps `particles.jump_width = 0`.

## The blip against L1: three forms of conductivity

Where does the conductivity's cost in L1(rho) come from? Sod at n = 1800, `compare --window`
over the rarefaction (0.1:0.5), the contact (0.5:0.78) and the shock (0.78:0.9), mean over the
particles in each window, 2026-12-21:

    sphtube init --scene sod -n 1800 [--set conductivity.form=price08] | sphtube run | sphtube compare --window A:B

| scheme | rarefaction | contact | shock |
|---|---|---|---|
| sod's (no conductivity) | 6.60e-4 | 5.91e-4 | 2.23e-3 |
| price08, alpha_u = 1 | 6.31e-4 | 1.50e-3 | 2.39e-3 |

All of it is at the contact: the conductivity diffuses u across it, and at equal pressure that
widens the density jump. Two other forms were measured with a temporary change to
`price08_conductivity.hpp` (not kept), to see whether a conductivity that spares the contact
in equilibrium does better: "pressure", the flux of Price (2008) with the jump u_i - u_j
replaced by (p_i - p_j) / ((gamma - 1) rhobar_ij), which vanishes at a contact without a blip;
and "entropy", Price's flux times |A_i - A_j| / max(A_i, A_j) with A = p / rho^gamma, which
vanishes in a rarefaction and nearly so in a weak shock (A changes by 5% across Sod's). Sod
at n = 1800, the whole window:

| form | alpha_u | L1(rho) | L1(rho), spatial | blip | u spike | head overshoot |
|---|---|---|---|---|---|---|
| none | - | 7.31e-4 | 9.10e-4 | 10.1% | 7.1% | 1.09% |
| price08 | 0.1 | 8.03e-4 | 1.03e-3 | 3.5% | 0.4% | 1.08% |
| price08 | 0.25 | 8.47e-4 | 1.11e-3 | 2.4% | 0 | 1.06% |
| price08 | 0.5 | 8.76e-4 | 1.17e-3 | 1.5% | 0 | 1.03% |
| price08 | 1 | 9.30e-4 | 1.27e-3 | 1.0% | 0 | 0.96% |
| price08 | 2 | 1.01e-3 | 1.44e-3 | 0.76% | 0 | 0.84% |
| pressure | 0.1 | 7.61e-4 | 9.75e-4 | 4.5% | 3.6% | 1.04% |
| pressure | 0.5 | 8.11e-4 | 1.10e-3 | 2.8% | 0.02% | 0.85% |
| pressure | 1 | 8.77e-4 | 1.22e-3 | 2.1% | 0 | 0.65% |
| pressure | 2 | 1.06e-3 | 1.49e-3 | 1.6% | 0 | 0.38% |
| pressure | 4 | 1.48e-3 | 1.98e-3 | 1.4% | 0.4% | 0.17% |
| entropy | 0.1 | 7.57e-4 | 9.52e-4 | 6.2% | 4.0% | 1.09% |
| entropy | 0.5 | 7.96e-4 | 1.02e-3 | 4.3% | 1.8% | 1.09% |
| entropy | 1 | 8.21e-4 | 1.06e-3 | 2.8% | 0 | 1.09% |
| entropy | 2 | 8.51e-4 | 1.11e-3 | 2.2% | 0 | 1.09% |
| entropy | 4 | 8.72e-4 | 1.14e-3 | 1.5% | 0 | 1.08% |

At alpha_u = 1 the contact window's L1 is 1.15e-3 (pressure) and 9.75e-4 (entropy) against
1.50e-3 (price08) and 5.91e-4 without. The three forms lie on one curve of blip against L1: a
blip of 2.2-2.4% costs 16% in L1, 1.5% costs 19-20%, whichever form. The blip is made at the
start, where the initial jump in p is the contact's own, so any form that removes it acts there
then, and what it heats stays as a wider contact: no dissipation of this kind gives a blip of
2% at no cost in L1 (Puri & Ramachandran 2013, arXiv:1311.2167, "SPH entropy errors and the pressure blip", reach the same
conclusion, that the error is made at start-up and only dissipation removes it). The
pressure-energy force, 1.5% at 11% more L1 (above), remains the cheapest blip. The pressure form
brings the rarefaction head's overshoot to 0.38% at alpha_u = 2 (the target's 0.5%), at 45%
more L1, so neither form was kept.
TEXT
} >> "$tmp/report.md"
{
  echo
  echo "## Scheme per scene"
  echo
  echo "Each built-in problem's scheme, chosen from measurement: every variant below at the scene's"
  echo "own n and twice it, and the variant of least L1(rho) at 2n chosen where it is 5% or more below"
  echo "the scene's scheme before (a change of scheme must pay for itself). \`scene\` is the scene's"
  echo "scheme now, so a scene whose choice was made shows it as \`scene\`, and the summary's last"
  echo "choice column says \`scene\` everywhere once the choices are made. Made by"
  echo "\`scripts/scheme-choice.sh\`; the choices made so far, each with its reason in the scene's file:"
  echo
  echo "| scene | scheme before | chosen | L1 rho at 2n before | after | contact metrics before, after |"
  echo "|---|---|---|---|---|---|"
  echo "| toro-2 | sod's | + conductivity | 1.45e-3 | 1.32e-3 | blip 0.40, 0.49 of p* = 0.0019 (a trivial contact) |"
  echo "| noh | sod's | + conductivity | 2.04e-2 | 1.80e-2 | collision rho -0.36, -0.094; blip 0.31, 0.005 |"
  echo "| vacuum | sod's | + conductivity | 5.06e-4 | 4.74e-4 | - |"
  echo "| vacuum-generation | sod's | + conductivity | 1.50e-3 | 1.41e-3 | - |"
  echo "| shu-osher | sod's | reconstructed viscosity | 5.08e-3 | 3.22e-3 | - |"
  echo "| lax | sod's | pressure-energy | 3.93e-3 | 3.70e-3 | blip 0.54, 0.31 |"
  echo "| stationary-contact | sod's | pressure-energy | 8.93e-4 | 5.26e-4 | blip 0.123, 0.019 |"
  echo
  echo "Left as they were: the rest, whose best variant is within 5% (toro-3, toro-4: recon 1-2%"
  echo "below; sjogreen: conductivity 4% below) or is the scene's own. No variant reaches issue 9's"
  echo "contact targets on Sod at no cost in L1: the conductivity takes the blip from 10% to 1.5% at"
  echo "n = 900 for 19% in L1(rho); pressure-energy with the conductivity to 0.6% (0.5% at 1800,"
  echo "shrinking with n, u spike 0) for 27%."
  echo
  bash "$top/scripts/scheme-choice.sh"
} >> "$tmp/report.md"
mv "$tmp/report.md" "$out/ACCURACY.md"
mv "$tmp/sod-work-precision.png" "$out/sod-work-precision.png"
echo "accuracy-report: wrote $out/ACCURACY.md and $out/sod-work-precision.png" >&2
