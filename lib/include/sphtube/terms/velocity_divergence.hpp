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
  // Over real particles [i0, i1): the two flags tested outside the loop,
  // the arrays restrict from the block's start, and a whole block's count a
  // constant (term.hpp, kPairBlock), so that it vectorises.
  template <class SumColumn>
  void end_range(const Fluid& f, const SumColumn& sums, TermContext& ctx, std::size_t i0, std::size_t i1) noexcept {
    if (i0 >= i1) return;
    const std::size_t k0 = f.real(i0), n = i1 - i0;
    const Sum* sum = &sums[k0];
    const double *omega = f.omega.data() + k0, *rho = f.rho.data() + k0, *h = ctx.s.h.data() + i0;
    double* div_out = keep ? div_v.data() + i0 : nullptr;
    double* dh_dt = h_rate ? ctx.rates.dh_dt.data() + i0 : nullptr;
    const auto loop = [&]<bool kKeep, bool kRate>() {
      if (n == kPairBlock)
        end_loop<kKeep, kRate>(kPairBlock, sum, omega, rho, h, div_out, dh_dt);
      else
        end_loop<kKeep, kRate>(n, sum, omega, rho, h, div_out, dh_dt);
    };
    if (keep && h_rate)
      loop.template operator()<true, true>();
    else if (keep)
      loop.template operator()<true, false>();
    else if (h_rate)
      loop.template operator()<false, true>();
  }
  template <bool kKeep, bool kRate>
  [[gnu::always_inline]] static void end_loop(std::size_t n, const Sum* __restrict sum, const double* __restrict omega,
                                              const double* __restrict rho, const double* __restrict h,
                                              double* __restrict div_out, double* __restrict dh_dt) noexcept {
    for (std::size_t b = 0; b < n; ++b) {
      const double div = -sum[b].sum / (omega[b] * rho[b]);
      if constexpr (kKeep) div_out[b] = div;
      if constexpr (kRate) dh_dt[b] = h[b] * div;
    }
  }
  void outputs(PassOutputs& out) const noexcept { out.div_v = div_v; }
  template <class Fn>
  void for_each_array(Fn&& fn) {
    fn(div_v);
  }
};

}  // namespace sphtube
