// The viscosity switch of Cullen & Dehnen (2010), MNRAS 408, 669, sect. 3,
// in 1D (no shear limiter):
//   A_i = max(-d(div v)_i/dt, 0) where div v < 0, else 0
//   alpha_loc = max(alpha_min, alpha_max H_i^2 A_i / (v_sig,i^2 + H_i^2 A_i))
//   alpha rises to alpha_loc at once and decays towards it on
//   tau = H_i / (2 l v_sig,i),  l = 0.05
//   v_sig,i = max over r < H_i of cbar_ij - min(w_ij, 0) (no beta)
// with H_i the kernel support radius. d(div v)/dt is the change of div v
// over the step. The switch reads div v (velocity_divergence.hpp) and its
// own signal velocity, a term of the force pass (CullenDehnenSignal).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "sphtube/terms/alpha_switch.hpp"
#include "sphtube/terms/term.hpp"

namespace sphtube {

// v_sig,i of the switch, a term of the force pass.
struct CullenDehnenSignal : TermBase {
  std::vector<double> v_sig;  // per real particle, from the last force pass

  struct Sum {
    double v_sig = 0.0;
    void merge(const Sum& o) noexcept { v_sig = std::max(v_sig, o.v_sig); }
  };
  void init(ParticleState& s) { v_sig.assign(s.size(), 0.0); }
  Sum start(const Fluid& f, std::size_t k) const noexcept { return {f.cs[k]}; }
  void pair(const Pair& pr, const Input&, const Input&, PairForce&, Sum& sum_i, Sum& sum_j) const noexcept {
    const Fluid& f = pr.f;
    const double v = 0.5 * (f.cs[pr.i] + f.cs[pr.j]) - std::min(pr.w_ij, 0.0);
    // beyond H_i the pair leaves v_sig,i as it is (0 is below cs_i)
    sum_i.v_sig = pr.r < f.reach(pr.i) ? v : 0.0;
    sum_j.v_sig = pr.r < f.reach(pr.j) ? v : 0.0;
  }
  void end(const Fluid&, std::size_t, std::size_t i, const Sum& sum, TermContext&) noexcept { v_sig[i] = sum.v_sig; }
  void outputs(PassOutputs& out) const noexcept { out.v_sig = v_sig; }
  template <class Fn>
  void for_each_array(Fn&& fn) {
    fn(v_sig);
  }
};

class CullenDehnenSwitch final : public DivergenceRateSwitch {
 public:
  static constexpr double kDecay = 0.05;  // l

  // support: H / h of the kernel
  CullenDehnenSwitch(double alpha_max, double alpha_min, double support)
      : DivergenceRateSwitch(alpha_max, alpha_min), support_(support) {}

  // The new alpha over dt for shock indicator A (H^2 A precomputed).
  static double update(double alpha, double dt, double h2a, double support_h, double v_sig, double alpha_min,
                       double alpha_max) noexcept {
    const double alpha_loc = std::max(alpha_min, alpha_max * h2a / (v_sig * v_sig + h2a));
    if (alpha < alpha_loc) return alpha_loc;
    const double tau = support_h / (2.0 * kDecay * v_sig);
    return alpha_loc + (alpha - alpha_loc) * std::exp(-dt / tau);
  }
  void end_step(double dt, TermContext& ctx, const PassOutputs& out) override {
    for (std::size_t i = ctx.first; i < ctx.last; ++i) {
      const double ddiv_dt = div_v_rate(out, i, dt);
      const double indicator = out.div_v[i] < 0.0 ? std::max(-ddiv_dt, 0.0) : 0.0;
      const double support_h = support_ * ctx.s.h[i];
      const double h2a = support_h * support_h * indicator;
      ctx.s.alpha[i] = update(ctx.s.alpha[i], dt, h2a, support_h, out.v_sig[i], alpha_min(), alpha_max());
    }
    remember(out);
  }

 private:
  double support_;
};

}  // namespace sphtube
