// The pressure force and p dV heating with fixed h, "vanilla" SPH with the
// symmetric pair kernel Wbar (Monaghan 1992, ARA&A 30, 543,
// in 1D; the worksheet's equations):
//   dv_i/dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) dWbar_ij/dx_i
//   du_i/dt = 1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) v_ij dWbar_ij/dx_i
// (Omega = 1 here, so the input is the same p / (Omega rho^2).)
#pragma once

#include "sphtube/terms/term.hpp"

namespace sphtube {

struct FixedHForce : TermBase {
  static constexpr bool kAdaptiveH = false;
  struct Input {
    double pressure_term;  // p / rho^2
  };
  Input input(const ParticleState&, std::size_t, const Fluid& f, std::size_t k) const noexcept {
    return {f.p[k] / (f.omega[k] * f.rho[k] * f.rho[k])};
  }
  void pair(const Pair& pr, const Input& in_i, const Input& in_j, PairForce& out, Sum&, Sum&) const noexcept {
    const double sum = in_i.pressure_term + in_j.pressure_term;
    out.force = sum * pr.grad_mean;
    out.heat_i = out.heat_j = 0.5 * sum * pr.v_ij * pr.grad_mean;
  }
};

}  // namespace sphtube
