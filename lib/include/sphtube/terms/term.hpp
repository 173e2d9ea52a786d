// The hooks every SPH term has, and what its pair function sees.
//
// A term is one small type (one header under terms/) in the style of
// the hydro schemes of SWIFT (Schaller et al. 2024, MNRAS 530, 2378:
// per-particle hooks and pair functions, the loop knowing no physics):
//   init(s)                    once, before the first force pass
//   Input  input(s, i, f, k)   what the pairs read of extended particle k
//                              (real particle i, or the ghost of i)
//   Sum    start(f, k)         its per-particle accumulator before the pairs
//   pair(pr, in_i, in_j, force, sum_i, sum_j)
//                              one pair, i left of j: adds to `force` (the
//                              force form sets it, other terms add) and sets
//                              sum_i, sum_j to the pair's share, which the
//                              loop merges into the particles' sums
//   end(f, k, i, sum, ctx)     after the pairs, per real particle i
//   limit(f, k, i, sum, ctx, acc), dt(acc)
//                              its time-step condition, folded over the
//                              moving particles (has_limit() false: none)
//   end_range, limit_range     instead of end and limit: loops over a
//                              block's particles, which can vectorise
//   outputs(out)               what it leaves per real particle for the
//                              viscosity switches (alpha_switch.hpp)
// A term without one of them inherits TermBase's empty one. Sum::merge adds
// one share to a sum (or takes the max); the loop merges in a fixed order,
// so a run does not depend on timing.
// The scheme's compile-time list of terms is chosen in scheme_table.hpp; the
// pair pass (force_pass.hpp) is generic over the list.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "sphtube/neighbours.hpp"
#include "sphtube/state.hpp"

namespace sphtube {

// The fluid as the pair pass reads it: left ghosts, the real particles,
// right ghosts, sorted by x (positions and the ghost map in `layer`).
// Ghosts copy their source particle, velocity mirrored in a wall. Built
// for one kernel: a Fluid without its support would find no pairs.
struct Fluid {
  explicit Fluid(double kernel_support) noexcept : support(kernel_support) {}
  GhostLayer layer;
  std::vector<double> v, m, h, inv_h, rho, u, p, cs, omega;
  double support;  // the kernel's support in units of h
  // The pressure-energy force's grad-h term G (pressure_energy_force.hpp);
  // empty for every other force. p is then its smoothed pressure.
  std::vector<double> p_grad_h;
  std::size_t size() const noexcept { return layer.x.size(); }
  std::size_t real(std::size_t i) const noexcept { return layer.first_real + i; }
  double reach(std::size_t k) const noexcept { return support * h[k]; }  // the kernel's support at h_k
};

// One pair, i left of j (x_i <= x_j), in the glossary's names, with the
// kernel gradients at both smoothing lengths.
struct Pair {
  const Fluid& f;
  std::size_t i, j;
  double r;          // |dx_ij|
  double dx_ij;      // x_i - x_j
  double v_ij;       // v_i - v_j
  double w_ij;       // v_ij . r_hat_ij
  double dw_dr_i;    // dW/dr (r, h_i)
  double dw_dr_j;    // dW/dr (r, h_j)
  double grad_i;     // dW_ij(h_i)/dx_i = dW/dr r_hat_ij
  double grad_j;     // dW_ij(h_j)/dx_i
  double grad_mean;  // dWbar_ij/dx_i, Wbar = (W(h_i) + W(h_j)) / 2 (Monaghan 1992, ARA&A 30, 543)
};

template <class Kernel>
[[gnu::always_inline]] inline Pair make_pair(const Fluid& f, std::size_t i, std::size_t j) noexcept {
  const double dx_ij = f.layer.x[i] - f.layer.x[j];
  const double r = -dx_ij;
  const double sign = r > 0.0 ? -1.0 : 0.0;  // r_hat_ij = dx_ij / r
  const double v_ij = f.v[i] - f.v[j];
  // dW/dr = sigma / h^2 f'(r / h), with 1/h precomputed per particle
  const double inv_h_i = f.inv_h[i], inv_h_j = f.inv_h[j];
  const double dw_dr_i = Kernel::kSigma * inv_h_i * inv_h_i * Kernel::df(r * inv_h_i);
  const double dw_dr_j = inv_h_j == inv_h_i ? dw_dr_i : Kernel::kSigma * inv_h_j * inv_h_j * Kernel::df(r * inv_h_j);
  const double grad_i = sign * dw_dr_i;
  const double grad_j = sign * dw_dr_j;
  return Pair{f, i, j, r, dx_ij, v_ij, v_ij * sign, dw_dr_i, dw_dr_j, grad_i, grad_j, 0.5 * (grad_i + grad_j)};
}

// A pair's share of the momentum and energy equations, per unit partner
// mass: dv_i/dt -= m_j force, dv_j/dt += m_i force, du_i/dt += m_j heat_i,
// du_j/dt += m_i heat_j. Equal and opposite by construction.
struct PairForce {
  double force = 0.0;
  double heat_i = 0.0, heat_j = 0.0;
};

// What end(), limit() and end_step() may read and write: the real
// particles' state and rates, and the step's facts.
struct TermContext {
  ParticleState& s;
  Rates& rates;
  const Fluid& f;
  std::size_t first, last;  // the moving particles [first, last)
};

// What the force pass leaves per real particle for the viscosity switches,
// which run once per step outside the pass (alpha_switch.hpp). A span is
// empty when no term of the pass gives it.
struct PassOutputs {
  std::span<const double> div_v;  // velocity_divergence.hpp
  std::span<const double> v_sig;  // the Cullen-Dehnen signal velocity
};

struct TermBase {
  // true: the force reads the smoothed pressure of pressure-energy SPH, which
  // the scheme then puts in Fluid::p (and its grad-h term in p_grad_h)
  // instead of the pressure of the equation of state.
  static constexpr bool kSmoothedPressure = false;
  // true: pair() is cheap enough to evaluate for every pair of a band,
  // neighbours or not (results of non-neighbours are discarded), which the
  // banded pair pass does so that its loop can vectorise (it does when
  // pair() is arithmetic and selects); false (an iteration, as a star
  // state's): only for neighbours.
  static constexpr bool kVectorPair = true;
  struct Input {};
  struct Sum {
    void merge(const Sum&) noexcept {}
  };
  // Limits are joined over the threads' pieces: a merge must be exact (a
  // min or a max, never a sum), so that one thread gives all threads' bits
  // (a run may put any step on one, lib/src/scheme/thread_choice.hpp).
  struct Limit {
    void merge(const Limit&) noexcept {}
  };
  void init(ParticleState&) {}
  // A term with its own Input or Sum and no input() or start() gets them
  // value-initialised (see input_of, start_of).
  void pair(const Pair&, const auto&, const auto&, PairForce&, auto&, auto&) const noexcept {}
  // Per real particle i (extended index k) after the pairs, and over the
  // moving ones the time-step limit. A term may give instead loops over a
  // block's real particles, end_range(f, sums, ctx, i0, i1), and over its
  // moving ones, limit_range(f, sums, ctx, m0, m1, acc), with sums by
  // extended index, which the pass then calls (velocity_divergence.hpp,
  // courant_condition.hpp).
  void end(const Fluid&, std::size_t, std::size_t, const auto&, TermContext&) noexcept {}
  void limit(const Fluid&, std::size_t, std::size_t, const auto&, const TermContext&, auto&) const noexcept {}
  double dt(const auto&) const noexcept { return std::numeric_limits<double>::infinity(); }
  // false: limit() would change nothing this run, and the pass skips it
  bool has_limit() const noexcept { return true; }
  void outputs(PassOutputs&) const noexcept {}
  // Per-particle arrays the term keeps (for the sort that restores x order).
  template <class Fn>
  void for_each_array(Fn&&) {}
};

// Particles per block of the pair pass (force_pass.hpp): its end and limit
// loops run over a block's particles, and a loop whose count is a constant
// multiple of the vector's can vectorise at -O2 (GCC 12's very cheap cost
// model takes no loop that needs a scalar epilogue or a run-time alias check).
inline constexpr std::size_t kPairBlock = 32;

// least = min(least, value(i)) over i in [i0, i1) (fold_min), or the
// largest likewise (fold_max), in four lanes so that the loop vectorises:
// a minimum is exact, so the lanes' order changes no bit (but for which
// zero wins a tie of -0 and +0), and a NaN value is passed over, as
// std::min(least, NaN) passes it over.
template <class Better, class Value>
[[gnu::always_inline]] inline void fold_lanes(std::size_t i0, std::size_t i1, double& best, Better better,
                                              Value&& value) noexcept {
  constexpr std::size_t kLanes = 4;
  double lane[kLanes];
  for (double& l : lane) l = best;
  std::size_t i = i0;
  for (; i + kLanes <= i1; i += kLanes)
    for (std::size_t l = 0; l < kLanes; ++l) {
      const double x = value(i + l);
      lane[l] = better(x, lane[l]) ? x : lane[l];
    }
  for (; i < i1; ++i) {
    const double x = value(i);
    lane[0] = better(x, lane[0]) ? x : lane[0];
  }
  for (const double l : lane) best = better(l, best) ? l : best;
}
template <class Value>
[[gnu::always_inline]] inline void fold_min(std::size_t i0, std::size_t i1, double& least, Value&& value) noexcept {
  fold_lanes(i0, i1, least, [](double x, double y) { return x < y; }, value);
}
template <class Value>
[[gnu::always_inline]] inline void fold_max(std::size_t i0, std::size_t i1, double& most, Value&& value) noexcept {
  fold_lanes(i0, i1, most, [](double x, double y) { return x > y; }, value);
}

// Whether a term names an input() or a start() at all (a single function;
// an overloaded or template one is not seen). A term that names one whose
// signature the pass's call does not match would get a value-initialised
// Input or Sum in silence: input_of and start_of make that a compile error.
template <class Term>
concept declares_input = requires { &Term::input; };
template <class Term>
concept declares_start = requires { &Term::start; };

template <class Term>
typename Term::Input input_of(const Term& term, const ParticleState& s, std::size_t i, const Fluid& f,
                              std::size_t k) noexcept {
  constexpr bool takes = requires { term.input(s, i, f, k); };
  static_assert(!declares_input<Term> || takes, "input(s, i, f, k) does not take the pass's arguments");
  if constexpr (takes)
    return term.input(s, i, f, k);
  else
    return {};
}

template <class Term>
typename Term::Sum start_of(const Term& term, const Fluid& f, std::size_t k) noexcept {
  constexpr bool takes = requires { term.start(f, k); };
  static_assert(!declares_start<Term> || takes, "start(f, k) does not take the pass's arguments");
  if constexpr (takes)
    return term.start(f, k);
  else
    return {};
}

}  // namespace sphtube
