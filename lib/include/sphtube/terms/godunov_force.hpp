// Godunov SPH: the pressure force and heating of each pair from the star
// state (p*, v*) of the Riemann problem between the pair's two particles
// (Inutsuka 2002, J. Comput. Phys. 179, 238; in the form of Cha & Whitworth
// 2003, MNRAS 340, 73, and Murante et al. 2011, MNRAS 417, 136, with the
// particles' own kernel gradients), in 1D with P_k = 1 / (Omega_k rho_k^2)
// (Omega = 1 with fixed h):
//   dv_i/dt = -sum_j m_j p*_ij (P_i dW_ij(h_i)/dx_i + P_j dW_ij(h_j)/dx_i)
//   du_i/dt =  sum_j m_j p*_ij (P_i dW_ij(h_i)/dx_i + P_j dW_ij(h_j)/dx_i) (v_i - v*_ij)
// In PairForce's terms (term.hpp): force = p* (P_i grad_i + P_j grad_j),
// heat_i = force (v_i - v*), heat_j = force (v* - v_j); so a pair's work
// m_i m_j force (v_i - v_j) is its heat m_i m_j (heat_i + heat_j), and
// momentum and energy are conserved per pair. The Riemann problem has i (the
// particle with the smaller x) on the left and j on the right, its states at
// the pair's midpoint from Reconstruction (reconstruction.hpp), its star
// state from Star (riemann_exact.hpp, riemann_hllc.hpp). The Riemann
// solver is the scheme's dissipation: no artificial viscosity or
// conductivity goes with it (scene.cpp refuses them).
#pragma once

#include "sphtube/riemann.hpp"
#include "sphtube/terms/reconstruction.hpp"
#include "sphtube/terms/term.hpp"

namespace sphtube {

// kAdaptive: adaptive h (the scheme then needs div v for dh/dt).
template <class Star, class Reconstruction, bool kAdaptive>
struct GodunovForce : TermBase {
  static constexpr bool kAdaptiveH = kAdaptive;
  // The star state is iterated (or branches per wave): a pair is worth
  // computing only for neighbours (force_pass.hpp).
  static constexpr bool kVectorPair = false;
  Star star;  // ExactStar or HllcStar

  struct Input {
    double pressure_term;  // 1 / (Omega rho^2)
    riemann::State state;  // rho, v, p
    [[no_unique_address]] typename Reconstruction::Slopes slopes;
  };
  Input input(const ParticleState&, std::size_t, const Fluid& f, std::size_t k) const noexcept {
    return {1.0 / (f.omega[k] * f.rho[k] * f.rho[k]), {f.rho[k], f.v[k], f.p[k]}, Reconstruction::slopes(f, k)};
  }
  void pair(const Pair& pr, const Input& in_i, const Input& in_j, PairForce& out, Sum&, Sum&) const noexcept {
    const double half_r = 0.5 * pr.r;
    const riemann::State left = Reconstruction::left(in_i.state, in_i.slopes, in_j.state, half_r);
    const riemann::State right = Reconstruction::right(in_j.state, in_j.slopes, in_i.state, half_r);
    const riemann::StarState s = star(left, right);
    out.force = s.p_star * (in_i.pressure_term * pr.grad_i + in_j.pressure_term * pr.grad_j);
    out.heat_i = out.force * (in_i.state.v - s.v_star);
    out.heat_j = out.force * (s.v_star - in_j.state.v);
  }
};

}  // namespace sphtube
