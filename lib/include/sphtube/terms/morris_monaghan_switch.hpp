// The viscosity switch of Morris & Monaghan (1997), JCP 136, 41, with the
// (alpha_max - alpha) source factor of Rosswog et al. (2000), A&A 360, 171:
//   d alpha/dt = -(alpha - alpha_min) / tau + max(-div v, 0) (alpha_max - alpha)
//   tau = h / (l cs),  l = 0.1 (they recommend 0.1 to 0.2)
// It reads div v (velocity_divergence.hpp).
#pragma once

#include <algorithm>

#include "sphtube/terms/alpha_switch.hpp"

namespace sphtube {

class MorrisMonaghanSwitch final : public AlphaSwitch {
 public:
  static constexpr double kDecay = 0.1;  // l
  using AlphaSwitch::AlphaSwitch;

  // alpha after dt with the rates frozen over the step, taken implicitly
  // (backward Euler) so that it cannot overshoot alpha_min or alpha_max:
  //   alpha' = (alpha + dt (alpha_min / tau + S alpha_max)) / (1 + dt (1 / tau + S))
  static double relax(double alpha, double dt, double inv_tau, double source, double alpha_min,
                      double alpha_max) noexcept {
    return (alpha + dt * (inv_tau * alpha_min + source * alpha_max)) / (1.0 + dt * (inv_tau + source));
  }
  void end_step(double dt, TermContext& ctx, const PassOutputs& out) override {
    for (std::size_t i = ctx.first; i < ctx.last; ++i) {
      const double inv_tau = kDecay * ctx.f.cs[ctx.f.real(i)] / ctx.s.h[i];
      ctx.s.alpha[i] = relax(ctx.s.alpha[i], dt, inv_tau, std::max(-out.div_v[i], 0.0), alpha_min(), alpha_max());
    }
  }
};

}  // namespace sphtube
