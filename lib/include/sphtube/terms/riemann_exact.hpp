// The star state of the pair's Riemann problem from the exact solver
// (Toro 2009, "Riemann Solvers and Numerical Methods for Fluid Dynamics",
// 3rd ed., ch. 4): p_star the root of eq. (4.5), v_star from eq. (4.9),
// p_star = 0 where vacuum forms (section 4.6). The iteration is the one
// riemann::Solver uses (riemann::star_state, lib/src/riemann.cpp), so the
// pairs and `sphtube compare` share one implementation.
#pragma once

#include "sphtube/riemann.hpp"

namespace sphtube {

struct ExactStar {
  double gamma;
  riemann::StarState operator()(const riemann::State& left, const riemann::State& right) const noexcept {
    return riemann::star_state(left, right, gamma);
  }
};

}  // namespace sphtube
