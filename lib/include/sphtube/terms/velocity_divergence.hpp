// The velocity divergence of every particle, for the smoothing-length rate
// and the viscosity switches (Price 2012, JCP 231, 759, sect. 2.4):
//   (div v)_i = -1 / (Omega_i rho_i) sum_j m_j v_ij dW_ij(h_i)/dx_i
// and with h = eta m / rho in 1D, dh/dt = -(h / rho) drho/dt = h div v.
#pragma once

#include <vector>

#include "sphtube/terms/term.hpp"

namespace sphtube {

struct VelocityDivergence : TermBase {
  bool h_rate;  // adaptive h: also dh/dt = h div v
  // A viscosity switch reads div v (outputs()): only then is it kept, per
  // real particle after each force pass (8 B per particle otherwise unread).
  bool keep = true;
  std::vector<double> div_v;

  struct Sum {
    double sum = 0.0;  // sum_j m_j v_ij dW_ij(h_i)/dx_i
    void merge(const Sum& o) noexcept { sum += o.sum; }
  };
  void init(ParticleState& s) {
    if (keep) div_v.assign(s.size(), 0.0);
  }
  void pair(const Pair& pr, const Input&, const Input&, PairForce&, Sum& sum_i, Sum& sum_j) const noexcept {
    sum_i.sum = pr.f.m[pr.j] * pr.v_ij * pr.grad_i;
    sum_j.sum = pr.f.m[pr.i] * pr.v_ij * pr.grad_j;
  }
  void end(const Fluid& f, std::size_t k, std::size_t i, const Sum& sum, TermContext& ctx) noexcept {
    const double div = -sum.sum / (f.omega[k] * f.rho[k]);
    if (keep) div_v[i] = div;
    if (h_rate) ctx.rates.dh_dt[i] = ctx.s.h[i] * div;
  }
  void outputs(PassOutputs& out) const noexcept { out.div_v = div_v; }
  template <class Fn>
  void for_each_array(Fn&& fn) {
    fn(div_v);
  }
};

}  // namespace sphtube
