// Signal-velocity artificial viscosity, Monaghan (1997) JCP 136, 298, sect. 4:
//   Pi_ij = -(alpha_ij / 2) v_sig w_ij / rhobar_ij   for approaching pairs (w_ij < 0)
//   v_sig = cs_i + cs_j - beta w_ij,  alpha_ij = (alpha_i + alpha_j) / 2
// added to the pair's force as Pi_ij dWbar_ij/dx_i, and to each particle's
// heating as 1/2 Pi_ij v_ij dWbar_ij/dx_i, so that the energy it takes
// from the motion is the heat it gives (Monaghan 1992, ARA&A 30, 543).
#pragma once

#include "sphtube/terms/term.hpp"
#include "sphtube/terms/viscosity_alpha.hpp"

namespace sphtube {

template <class Alpha>  // ConstantAlpha or ParticleAlpha
struct Monaghan97Viscosity : TermBase {
  Alpha alpha;  // the scene's alpha, or the switch's per particle
  double beta;

  using Input = typename Alpha::Input;
  Input input(const ParticleState& s, std::size_t i, const Fluid&, std::size_t) const noexcept {
    return alpha.input(s, i);
  }
  // Pi_ij of the approach speed w (the pair's w_ij, or the jump between
  // reconstructed states: reconstructed_dissipation.hpp)
  // (Computed for every pair and then selected, so that the banded pair
  // loop has no branch: force_pass.hpp.)
  static double pi_of(const Pair& pr, double w, double alpha_ij, double beta) noexcept {
    const double v_sig = pr.f.cs[pr.i] + pr.f.cs[pr.j] - beta * w;
    const double pi = -0.5 * alpha_ij * v_sig * w / (0.5 * (pr.f.rho[pr.i] + pr.f.rho[pr.j]));
    return w >= 0.0 ? 0.0 : pi;
  }
  static double pi_ij(const Pair& pr, double alpha_ij, double beta) noexcept {
    return pi_of(pr, pr.w_ij, alpha_ij, beta);
  }
  void pair(const Pair& pr, const Input& in_i, const Input& in_j, PairForce& out, Sum&, Sum&) const noexcept {
    add_viscosity(pr, pi_ij(pr, alpha.mean(in_i, in_j), beta), out);
  }
};

}  // namespace sphtube
