// The Courant condition and the signal velocity it uses.
//   signal: dt = C min_i h_i / v_sig,i, v_sig,i = max_j (cs_i + cs_j - beta min(w_ij, 0))
//           (Monaghan 1997, JCP 136, 298, sect. 4; a lone particle's is cs_i)
//   sound:  dt = C min_i h_i / max_i cs_i (the worksheet's)
#pragma once

#include <algorithm>

#include "sphtube/terms/term.hpp"

namespace sphtube {

struct CourantCondition : TermBase {
  double courant;  // C
  double beta;     // of v_sig, the viscosity's
  bool sound;      // the sound-speed form instead of the signal velocity

  struct Sum {
    double v_sig = 0.0;
    void merge(const Sum& o) noexcept { v_sig = std::max(v_sig, o.v_sig); }
  };
  struct Limit {
    double h_over_v_sig = kNoLimit, h_min = kNoLimit, cs_max = 0.0;
    void merge(const Limit& o) noexcept {
      h_over_v_sig = std::min(h_over_v_sig, o.h_over_v_sig);
      h_min = std::min(h_min, o.h_min);
      cs_max = std::max(cs_max, o.cs_max);
    }
  };
  static constexpr double kNoLimit = std::numeric_limits<double>::infinity();

  Sum start(const Fluid& f, std::size_t k) const noexcept { return {f.cs[k]}; }
  void pair(const Pair& pr, const Input&, const Input&, PairForce&, Sum& sum_i, Sum& sum_j) const noexcept {
    const double v_sig = pr.f.cs[pr.i] + pr.f.cs[pr.j] - beta * std::min(pr.w_ij, 0.0);
    sum_i.v_sig = sum_j.v_sig = v_sig;
  }
  // Over moving particles [i0, i1), each form folding only what its dt reads.
  template <class SumColumn>
  void limit_range(const Fluid& f, const SumColumn& sums, const TermContext& ctx, std::size_t i0, std::size_t i1,
                   Limit& acc) const noexcept {
    if (i0 >= i1) return;
    const double *h = ctx.s.h.data(), *cs = f.cs.data() + f.real(0);
    const Sum* sum = &sums[f.real(0)];  // sums and cs by real index from here
    if (sound) {
      fold_min(i0, i1, acc.h_min, [&](std::size_t i) { return h[i]; });
      fold_max(i0, i1, acc.cs_max, [&](std::size_t i) { return cs[i]; });
    } else {
      fold_min(i0, i1, acc.h_over_v_sig, [&](std::size_t i) { return h[i] / sum[i].v_sig; });
    }
  }
  double dt(const Limit& acc) const noexcept {
    return sound ? courant * acc.h_min / acc.cs_max : courant * acc.h_over_v_sig;
  }
};

// The force condition dt = C_F sqrt(min_i h_i / |dv_dt,i|) (Monaghan 1992,
// ARA&A 30, 543); C_F = 0 turns it off.
struct ForceCondition : TermBase {
  double factor;  // C_F

  struct Limit {
    double h_over_a = std::numeric_limits<double>::infinity();
    void merge(const Limit& o) noexcept { h_over_a = std::min(h_over_a, o.h_over_a); }
  };
  // min sqrt(h / |a|) = sqrt(min h / |a|): one root per step. a = 0 gives
  // h / 0 = inf (h > 0), which moves no minimum, so the loop needs no test.
  template <class SumColumn>
  void limit_range(const Fluid&, const SumColumn&, const TermContext& ctx, std::size_t i0, std::size_t i1,
                   Limit& acc) const noexcept {
    if (factor <= 0.0) return;
    const double *h = ctx.s.h.data(), *dv_dt = ctx.rates.dv_dt.data();
    fold_min(i0, i1, acc.h_over_a, [&](std::size_t i) { return h[i] / std::abs(dv_dt[i]); });
  }
  bool has_limit() const noexcept { return factor > 0.0; }
  double dt(const Limit& acc) const noexcept {
    return factor > 0.0 ? factor * std::sqrt(acc.h_over_a) : std::numeric_limits<double>::infinity();
  }
};

}  // namespace sphtube
