// The Cullen & Dehnen switch in the form of Price et al. (2018), PASA 35,
// e031 (the Phantom code's), in 1D, where the shear limiter is 1:
//   A_i = max(-d(div v)_i/dt, 0)
//   alpha_loc = max(alpha_min, min(alpha_max, 10 h_i^2 A_i / cs_i^2))
//   alpha rises to alpha_loc at once; above it, it decays towards it,
//   d alpha/dt = -(alpha - alpha_loc) / tau,  tau = h / (l cs),  l = 0.1,
//   taken implicitly (backward Euler) so that it cannot pass alpha_loc:
//   alpha' = (alpha + dt alpha_loc / tau) / (1 + dt / tau)
// Against cullen_dehnen_switch.hpp: the scales are h and cs, not H and the
// signal velocity, so it reads div v alone and runs on the same force pass
// as the Morris-Monaghan switch; the indicator also acts where div v > 0.
// d(div v)/dt is the change of div v over the step (Phantom takes it from
// the gradient of the acceleration instead).
#pragma once

#include <algorithm>

#include "sphtube/terms/alpha_switch.hpp"

namespace sphtube {

class Price18Switch final : public DivergenceRateSwitch {
 public:
  static constexpr double kDecay = 0.1;   // l
  static constexpr double kSource = 10.0;  // the 10 of alpha_loc
  using DivergenceRateSwitch::DivergenceRateSwitch;

  // alpha_loc for 10 h^2 A (`source`) and cs^2; cold gas under compression
  // (cs = 0) gets alpha_max, the formula's limit.
  static double alpha_loc(double source, double cs2, double alpha_min, double alpha_max) noexcept {
    if (!(source > 0.0)) return alpha_min;
    if (source >= alpha_max * cs2) return alpha_max;
    return std::max(alpha_min, source / cs2);
  }
  // alpha after dt for alpha_loc `target` and 1 / tau
  static double update(double alpha, double dt, double target, double inv_tau) noexcept {
    if (alpha < target) return target;
    return (alpha + dt * target * inv_tau) / (1.0 + dt * inv_tau);
  }
  void end_step(double dt, TermContext& ctx, const PassOutputs& out) override {
    for (std::size_t i = ctx.first; i < ctx.last; ++i) {
      const double h = ctx.s.h[i], cs = ctx.f.cs[ctx.f.real(i)];
      const double source = kSource * h * h * std::max(-div_v_rate(out, i, dt), 0.0);
      const double loc = alpha_loc(source, cs * cs, alpha_min(), alpha_max());
      ctx.s.alpha[i] = update(ctx.s.alpha[i], dt, loc, kDecay * cs / h);
    }
    remember(out);
  }
};

}  // namespace sphtube
