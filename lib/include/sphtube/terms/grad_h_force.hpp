// The pressure force and p dV heating with adaptive h and grad-h terms
// (Springel & Hernquist 2002, MNRAS 333, 649; Price 2012, JCP 231, 759,
// sect. 2.4, in 1D):
//   dv_i/dt = -sum_j m_j [p_i/(Omega_i rho_i^2) dW_ij(h_i)/dx_i
//                       + p_j/(Omega_j rho_j^2) dW_ij(h_j)/dx_i]
//   du_i/dt = p_i/(Omega_i rho_i^2) sum_j m_j v_ij dW_ij(h_i)/dx_i
#pragma once

#include "sphtube/terms/term.hpp"

namespace sphtube {

struct GradHForce : TermBase {
  static constexpr bool kAdaptiveH = true;  // with_switch adds div v for dh/dt
  struct Input {
    double pressure_term;  // p / (Omega rho^2)
  };
  Input input(const ParticleState&, std::size_t, const Fluid& f, std::size_t k) const noexcept {
    return {f.p[k] / (f.omega[k] * f.rho[k] * f.rho[k])};
  }
  void pair(const Pair& pr, const Input& in_i, const Input& in_j, PairForce& out, Sum&, Sum&) const noexcept {
    out.force = in_i.pressure_term * pr.grad_i + in_j.pressure_term * pr.grad_j;
    out.heat_i = in_i.pressure_term * pr.v_ij * pr.grad_i;
    out.heat_j = in_j.pressure_term * pr.v_ij * pr.grad_j;
  }
};

}  // namespace sphtube
