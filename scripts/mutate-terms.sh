#!/usr/bin/env bash
# Mutation testing of the terms (lib/include/sphtube/terms/) against their
# unit tests (tests/unit/test_terms.cpp): each mutant below is a factor 2 in
# one coefficient or a flipped sign in one contribution. The script applies
# it to a copy of lib/include (the tree and its build are never touched),
# compiles the unit tests against the copy, runs each test case, and prints
# the mutant with the test cases that failed, or SURVIVED. All 87 take
# about 7 minutes (one compile each); exit status 1 if any survives.
#   scripts/mutate-terms.sh [ID ...]   (default: every mutant)
# The library's regression scenes are not rerun here: a mutant there needs
# the scheme rebuilt (sod-morris-monaghan, sod-cullen-dehnen and
# sod-conductivity pin the L1 errors each term moves).
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cxx=${CXX:-g++}
flags=(-std=c++20 -O0)

# ID|header|sed expression|what it changes
mutants=$(cat <<'LIST'
V1|viscosity_alpha.hpp|s/0\.5 \* (a\.alpha + b\.alpha)/1.0 * (a.alpha + b.alpha)/|alpha_ij = (alpha_i + alpha_j) x 2 / 2
V2|viscosity_alpha.hpp|s/const double heat = 0\.5 \* pi_ij/const double heat = 1.0 * pi_ij/|heat split 1/2 -> 1
V3|viscosity_alpha.hpp|s/out\.force += pi_ij/out.force -= pi_ij/|viscosity force sign
V4|viscosity_alpha.hpp|s/out\.heat_\([ij]\) += heat;/out.heat_\1 -= heat;/|viscosity heat sign
M1|monaghan97_viscosity.hpp|s/return -0\.5 \* alpha_ij/return -1.0 * alpha_ij/|Monaghan97 alpha_ij / 2 -> alpha_ij
M2|monaghan97_viscosity.hpp|s/- beta \* w;/- 2.0 * beta * w;/|Monaghan97 beta x 2
M3|monaghan97_viscosity.hpp|s/(0\.5 \* (pr\.f\.rho/(1.0 * (pr.f.rho/|Monaghan97 rhobar x 2
M4|monaghan97_viscosity.hpp|s/return -0\.5 \* alpha_ij/return 0.5 * alpha_ij/|Monaghan97 Pi_ij sign
W1|worksheet_viscosity.hpp|s/const double h = 0\.5/const double h = 1.0/|worksheet hbar x 2
W2|worksheet_viscosity.hpp|s/epsilon \* epsilon \* h \* h/2.0 * epsilon * epsilon * h * h/|worksheet epsilon^2 x 2
W3|worksheet_viscosity.hpp|s/const double cs = 0\.5/const double cs = 1.0/|worksheet cbar x 2
W4|worksheet_viscosity.hpp|s/const double rho = 0\.5/const double rho = 1.0/|worksheet rhobar x 2
W5|worksheet_viscosity.hpp|s/beta \* phi \* phi/2.0 * beta * phi * phi/|worksheet beta x 2
W6|worksheet_viscosity.hpp|s/(-alpha_ij \* cs/(-2.0 * alpha_ij * cs/|worksheet alpha x 2
W7|worksheet_viscosity.hpp|s/return (-alpha_ij/return -(-alpha_ij/|worksheet Pi_ij sign
C1|price08_conductivity.hpp|s/return alpha_u \*/return 2.0 * alpha_u */|alpha_u x 2
C2|price08_conductivity.hpp|s/const double rho = 0\.5/const double rho = 1.0/|conductivity rhobar x 2
C3|price08_conductivity.hpp|s/(0\.5 \* (pr\.dw_dr_i/(1.0 * (pr.dw_dr_i/|conductivity dWbar/dr x 2
C4|price08_conductivity.hpp|s/out\.heat_i += flux;/out.heat_i -= flux;/;s/out\.heat_j -= flux;/out.heat_j += flux;/|conductivity flux sign
C5|price08_conductivity.hpp|s/out\.heat_j -= flux;/out.heat_j += flux;/|conductivity not antisymmetric
C6|price08_conductivity.hpp|s/std::abs(f\.p\[pr\.i\] - f\.p\[pr\.j\]) \/ rho/std::abs(f.p[pr.i] - f.p[pr.j]) \/ (2.0 * rho)/|v_sig,u^2 / 2
G1|grad_h_force.hpp|s/out\.force = in_i\.pressure_term \* pr\.grad_i + in_j\.pressure_term \* pr\.grad_j;/out.force = -(in_i.pressure_term * pr.grad_i + in_j.pressure_term * pr.grad_j);/|grad-h force sign
G2|grad_h_force.hpp|s/+ in_j\.pressure_term \* pr\.grad_j;/+ 2.0 * in_j.pressure_term * pr.grad_j;/|grad-h force, j term x 2
G3|grad_h_force.hpp|s/out\.heat_i = in_i/out.heat_i = 2.0 * in_i/|grad-h heat_i x 2
G4|grad_h_force.hpp|s/(f\.omega\[k\] \* f\.rho/(2.0 * f.omega[k] * f.rho/|grad-h Omega x 2
G5|grad_h_force.hpp|s/out\.heat_i = in_i\.pressure_term \* pr\.v_ij/out.heat_i = -in_i.pressure_term * pr.v_ij/|grad-h heat sign
F1|fixed_h_force.hpp|s/out\.force = sum \*/out.force = -sum */|fixed-h force sign
F2|fixed_h_force.hpp|s/= 0\.5 \* sum/= 1.0 * sum/|fixed-h heat 1/2 -> 1
F3|fixed_h_force.hpp|s/= 0\.5 \* sum/= -0.5 * sum/|fixed-h heat sign
D1|velocity_divergence.hpp|s/const double div = -sum\[b\]\.sum/const double div = sum[b].sum/|div v sign
D2|velocity_divergence.hpp|s/sum_i\.sum = pr\.f\.m/sum_i.sum = 2.0 * pr.f.m/|div v, i's share x 2
D3|velocity_divergence.hpp|s/dh_dt\[b\] = h\[b\] \* div;/dh_dt[b] = 2.0 * h[b] * div;/|dh/dt x 2
D4|velocity_divergence.hpp|s/sum_j\.sum = pr\.f\.m/sum_j.sum = 2.0 * pr.f.m/|div v, j's share x 2
MM1|morris_monaghan_switch.hpp|s/kDecay = 0\.1;/kDecay = 0.2;/|Morris-Monaghan kDecay x 2
MM2|morris_monaghan_switch.hpp|s/std::max(-out\.div_v\[i\], 0\.0)/std::max(out.div_v[i], 0.0)/|Morris-Monaghan source sign
MM3|morris_monaghan_switch.hpp|s/source \* alpha_max))/2.0 * source * alpha_max))/|relax: S alpha_max x 2
MM4|morris_monaghan_switch.hpp|s/(inv_tau + source))/(inv_tau + 2.0 * source))/|relax: S in the denominator x 2
MM5|morris_monaghan_switch.hpp|s/(inv_tau \* alpha_min/(2.0 * inv_tau * alpha_min/|relax: alpha_min / tau x 2
CD1|cullen_dehnen_switch.hpp|s/kDecay = 0\.05;/kDecay = 0.1;/|Cullen-Dehnen kDecay x 2
CD2|cullen_dehnen_switch.hpp|s/(2\.0 \* kDecay/(4.0 * kDecay/|Cullen-Dehnen the 2 in tau x 2
CD3|cullen_dehnen_switch.hpp|s/std::exp(-dt \/ tau)/std::exp(dt \/ tau)/|Cullen-Dehnen decay sign
CD4|cullen_dehnen_switch.hpp|s/alpha_max \* h2a \//2.0 * alpha_max * h2a \//|alpha_loc numerator x 2
CD5|cullen_dehnen_switch.hpp|s/0\.5 \* (f\.cs/1.0 * (f.cs/|Cullen-Dehnen v_sig cbar x 2
CD6|cullen_dehnen_switch.hpp|s/std::max(-ddiv_dt, 0\.0)/std::max(ddiv_dt, 0.0)/|shock indicator sign
CD7|cullen_dehnen_switch.hpp|s/(v_sig \* v_sig + h2a)/(v_sig * v_sig + 2.0 * h2a)/|alpha_loc denominator H^2 A x 2
P1|price18_switch.hpp|s/kDecay = 0\.1;/kDecay = 0.2;/|Price18 decay constant l x 2
P2|price18_switch.hpp|s/kSource = 10\.0;/kSource = 20.0;/|Price18 the 10 of alpha_loc x 2
P3|price18_switch.hpp|s/std::max(-div_v_rate(out, i, dt), 0\.0)/std::max(div_v_rate(out, i, dt), 0.0)/|Price18 indicator sign
P4|price18_switch.hpp|s/std::max(alpha_min, source \/ cs2)/std::max(alpha_min, source \/ (2.0 * cs2))/|Price18 alpha_loc cs^2 x 2
P5|price18_switch.hpp|s/(alpha + dt \* target \* inv_tau)/(alpha + 2.0 * dt * target * inv_tau)/|Price18 decay towards alpha_loc x 2
P6|price18_switch.hpp|s/kSource \* h \* h \*/kSource * h */|Price18 h^2 -> h
P7|price18_switch.hpp|s/if (alpha < target) return target;/if (alpha > target) return target;/|Price18 jump from below -> from above
R1|alpha_switch.hpp|s/\/ dt : 0\.0;/\/ (2.0 * dt) : 0.0;/|d(div v)/dt x 2
R2|alpha_switch.hpp|s/(out\.div_v\[i\] - div_v_previous_\[i\])/(div_v_previous_[i] - out.div_v[i])/|d(div v)/dt sign
T1|courant_condition.hpp|s/: courant \* acc\.h_over_v_sig/: 2.0 * courant * acc.h_over_v_sig/|Courant factor x 2 (signal)
T2|courant_condition.hpp|s/? courant \* acc\.h_min/? 2.0 * courant * acc.h_min/|Courant factor x 2 (sound)
T3|courant_condition.hpp|s/- beta \* std::min/- 2.0 * beta * std::min/|Courant v_sig beta x 2
T4|courant_condition.hpp|s/: courant \* acc\.h_over_v_sig/: -courant * acc.h_over_v_sig/|Courant factor sign
FC1|courant_condition.hpp|s/? factor \* std::sqrt/? 2.0 * factor * std::sqrt/|force condition C_F x 2
FC2|courant_condition.hpp|s/? factor \* std::sqrt/? -factor * std::sqrt/|force condition sign
FC3|courant_condition.hpp|s/return h\[i\] \/ std::abs(dv_dt\[i\]);/return h[i] \/ dv_dt[i];/|force condition without abs(a)
T5|courant_condition.hpp|s/return h\[i\] \/ sum\[i\]\.v_sig;/return h[i] \/ sum[i + 1].v_sig;/|Courant h_i over the next particle's v_sig
T6|courant_condition.hpp|s/fold_max(i0, i1, acc\.cs_max/fold_min(i0, i1, acc.cs_max/|Courant (sound) least cs for the largest
L1|term.hpp|s/  for (const double l : lane) best = better(l, best) ? l : best;/  best = lane[0];/|folds: lanes 1 to 3 dropped
L2|term.hpp|s/  for (; i < i1; ++i) {/  for (; i + 1 < i1; ++i) {/|folds: the tail's last value dropped
S1|summation_density.hpp|s/1\.0 + h_new \/ rho \* drho_dh/1.0 + 2.0 * h_new \/ rho * drho_dh/|Omega's term x 2
S2|summation_density.hpp|s/1\.0 + h_new \/ rho/1.0 - h_new \/ rho/|Omega's term sign
S3|summation_density.hpp|s/const double rho_h = eta \* m/const double rho_h = 2.0 * eta * m/|h = eta m / rho, eta x 2
S4|summation_density.hpp|s/-scale \* inv_h \* sum_g/-2.0 * scale * inv_h * sum_g/|drho/dh x 2
GS1|godunov_force.hpp|s/out\.force = s\.p_star \*/out.force = 2.0 * s.p_star */|gsph p* x 2
GS2|godunov_force.hpp|s/out\.heat_i = out\.force \* (in_i\.state\.v - s\.v_star)/out.heat_i = out.force * (s.v_star - in_i.state.v)/;s/out\.heat_j = out\.force \* (s\.v_star - in_j\.state\.v)/out.heat_j = out.force * (in_j.state.v - s.v_star)/|gsph heating sign
GS3|godunov_force.hpp|s/star(left, right)/star(right, left)/|gsph left and right states swapped
GS4|godunov_force.hpp|s/in_j\.pressure_term \* pr\.grad_j)/in_j.pressure_term * pr.grad_i)/|gsph j's gradient at h_i
GS5|reconstruction.hpp|s/return product > 0\.0 ? 2\.0 \* product \/ (minus + plus) : 0\.0;/return 0.5 * (minus + plus);/|slope limiter off (central difference)
GS6|reconstruction.hpp|s/return std::clamp(own + offset \* slope, std::min(own, other), std::max(own, other));/return own + offset * slope;/|face values not kept between the pair's
GS7|reconstruction.hpp|s/face(own\.rho, s\.rho, other\.rho, -half_r)/face(own.rho, s.rho, other.rho, half_r)/|right state's rho on the wrong side
GS8|riemann_hllc.hpp|s/p_0 <= p_k ? 1\.0/p_0 >= p_k ? 1.0/|HLLC shock factor q_K for the wrong branch
GS9|riemann_hllc.hpp|s/0\.5 \* (left\.p + right\.p + mass_l/0.25 * (left.p + right.p + mass_l/|HLLC p* / 2
RD1|reconstructed_dissipation.hpp|s/own + pr\.r \* damping(pr)/own + 0.5 * pr.r * damping(pr)/|reconstructed jump: r -> r / 2
RD2|reconstructed_dissipation.hpp|s/return std::clamp(reconstructed, std::min(own, 0\.0), std::max(own, 0\.0));/return reconstructed;/|reconstructed jump not kept between 0 and the own jump
RD3|reconstructed_dissipation.hpp|s/return std::exp(-x \* x);/return std::exp(x * x);/|close-pair damping sign
RD4|reconstructed_dissipation.hpp|s/pr\.r \* std::min(pr\.f\.inv_h/pr.r * std::max(pr.f.inv_h/|eta_ij = r / min(h) instead of r / max(h)
RD5|reconstructed_dissipation.hpp|s/kReconstructionEtaFold = 0\.2;/kReconstructionEtaFold = 0.4;/|eta_fold x 2
RD6|reconstructed_dissipation.hpp|s/? -v_jump : 0\.0;/? v_jump : 0.0;/|reconstructed viscosity w sign
RD7|reconstructed_dissipation.hpp|s/slope_of(f, k, f\.u)/slope_of(f, k, f.v)/|conductivity reconstructs u with v's slope
RD8|reconstructed_dissipation.hpp|s/out\.heat_i += flux;/out.heat_i -= flux;/;s/out\.heat_j -= flux;/out.heat_j += flux;/|reconstructed conductivity flux sign
RD9|reconstructed_dissipation.hpp|s/if (!(eta_ij < eta_crit)) return 1\.0;/if (!(eta_ij > eta_crit)) return 1.0;/|damping for far pairs instead of close ones
LIST
)

echo '#include <catch2/catch.hpp>' >"$work/main.cpp"
"$cxx" "${flags[@]}" -DCATCH_CONFIG_MAIN -c "$work/main.cpp" -o "$work/main.o"
# the exact Riemann solver that the gsph terms call (no term header is in it)
"$cxx" "${flags[@]}" -I"$top/lib/include" -c "$top/lib/src/riemann.cpp" -o "$work/riemann.o"
# the unmutated headers first: every test must pass, or a failure says nothing
"$cxx" "${flags[@]}" -I"$top/lib/include" -c "$top/tests/unit/test_terms.cpp" -o "$work/terms.o"
"$cxx" "$work/main.o" "$work/terms.o" "$work/riemann.o" -o "$work/terms"
"$work/terms" >/dev/null || { echo "the unit tests fail on the unmutated terms" >&2; exit 2; }
survived=0
while IFS='|' read -r id header expr what; do
  if [ $# -gt 0 ] && ! printf '%s\n' "$@" | grep -qxF "$id"; then continue; fi
  rm -rf "$work/include"
  cp -r "$top/lib/include" "$work/include"
  sed -i "$expr" "$work/include/sphtube/terms/$header"
  if cmp -s "$top/lib/include/sphtube/terms/$header" "$work/include/sphtube/terms/$header"; then
    echo "$id ($what): NOT APPLIED, the header changed"
    survived=1
    continue
  fi
  "$cxx" "${flags[@]}" -I"$work/include" -c "$top/tests/unit/test_terms.cpp" -o "$work/terms.o"
  "$cxx" "$work/main.o" "$work/terms.o" "$work/riemann.o" -o "$work/terms"
  # the test cases whose overall result is a failure, from Catch's XML report
  failed=$("$work/terms" -r xml 2>/dev/null |
    awk '/<TestCase name="/ { sub(/.*<TestCase name="/, ""); sub(/".*/, ""); name = $0 }
         /<OverallResult success="false"/ { printf "%s%s", sep, name; sep = "; " }' |
    sed 's/&amp;/\&/g; s/&apos;/'"'"'/g; s/&quot;/"/g') || true
  if [ -z "$failed" ]; then
    echo "$id ($what): SURVIVED"
    survived=1
  else
    echo "$id ($what): caught by $failed"
  fi
done <<<"$mutants"
exit "$survived"
