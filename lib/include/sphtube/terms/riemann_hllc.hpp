// The star state of the pair's Riemann problem from the HLLC solver
// (Toro, Spruce & Speares 1994, Shock Waves 4, 25; Toro 2009, "Riemann
// Solvers and Numerical Methods for Fluid Dynamics", 3rd ed., ch. 10), with
// the pressure-based wave speed estimates of the same chapter:
//   p_pvrs = (p_L + p_R)/2 - (v_R - v_L) rhobar abar / 2,
//            rhobar = (rho_L + rho_R)/2, abar = (a_L + a_R)/2,  p_0 = max(0, p_pvrs)
//   q_K    = 1 if p_0 <= p_K, else sqrt(1 + (gamma + 1)/(2 gamma) (p_0/p_K - 1))
//   S_L    = v_L - a_L q_L,  S_R = v_R + a_R q_R
// the contact speed
//   S* = (p_R - p_L + rho_L v_L (S_L - v_L) - rho_R v_R (S_R - v_R))
//        / (rho_L (S_L - v_L) - rho_R (S_R - v_R))
// and the star pressure as the mean of its left and right values
//   p* = (p_L + p_R + rho_L (S_L - v_L)(S* - v_L) + rho_R (S_R - v_R)(S* - v_R)) / 2
// (each side's value follows from the Rankine-Hugoniot conditions across
// S_K; they are equal for the HLLC state, and the mean is the symmetric
// form). p* < 0 (a strong rarefaction, vacuum) is set to 0.
// The equation numbers of the chapter could not be checked here, so only
// the chapter is cited; the formulas are written out in full instead.
#pragma once

#include <algorithm>
#include <cmath>

#include "sphtube/riemann.hpp"

namespace sphtube {

struct HllcStar {
  double gamma;
  riemann::StarState operator()(const riemann::State& left, const riemann::State& right) const noexcept {
    const double a_l = std::sqrt(gamma * left.p / left.rho);
    const double a_r = std::sqrt(gamma * right.p / right.rho);
    const double p_pvrs =
        0.5 * (left.p + right.p) - 0.125 * (right.v - left.v) * (left.rho + right.rho) * (a_l + a_r);
    const double p_0 = std::max(0.0, p_pvrs);
    const double shock_factor = (gamma + 1.0) / (2.0 * gamma);
    const auto q = [&](double p_k) { return p_0 <= p_k ? 1.0 : std::sqrt(1.0 + shock_factor * (p_0 / p_k - 1.0)); };
    const double s_l = left.v - a_l * q(left.p);
    const double s_r = right.v + a_r * q(right.p);
    const double mass_l = left.rho * (s_l - left.v);    // < 0
    const double mass_r = right.rho * (s_r - right.v);  // > 0
    const double s_star = (right.p - left.p + mass_l * left.v - mass_r * right.v) / (mass_l - mass_r);
    const double p_star =
        0.5 * (left.p + right.p + mass_l * (s_star - left.v) + mass_r * (s_star - right.v));
    riemann::StarState star;
    star.v_star = s_star;
    star.p_star = std::max(0.0, p_star);
    star.vacuum = !(p_star > 0.0);
    return star;
  }
};

}  // namespace sphtube
