// The SPH scheme of a 1D ideal gas as a Simulation: density and h, the
// equation of state, the force pass over the scheme's terms, the tube's
// ends (boundary.hpp), and the leapfrog step. One class per kernel and
// smoothing rule; the terms are the force pass's (scheme_table.hpp).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "scheme/force_pass.hpp"
#include "scheme/leapfrog.hpp"
#include "scheme/parallel.hpp"
#include "scheme/step_blocks.hpp"
#include "sphtube/boundary.hpp"
#include "sphtube/eos.hpp"
#include "sphtube/error.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/simulation.hpp"
#include "sphtube/terms/alpha_switch.hpp"
#include "sphtube/terms/summation_density.hpp"

namespace sphtube {

// Ghost layers are this much wider than the largest kernel support, so that
// a smoothing length that grows within kMaxHChange needs no rebuild.
inline constexpr double kGhostMargin = kMaxHChange;
// Rebuilding the ghost layer more often than this in one step means h is
// running away.
inline constexpr int kMaxGhostRebuilds = 8;
// "No particle" in a parallel search for the first bad one.
inline constexpr std::size_t kNoParticle = std::numeric_limits<std::size_t>::max();

template <class Kernel, class Smoothing>
class SphScheme final : public Simulation {
 public:
  SphScheme(const SceneParams& scene, ParticleState state, double time, long step, Smoothing smoothing,
            std::unique_ptr<ForcePass> pass, std::unique_ptr<AlphaSwitch> alpha_switch, Threads threads,
            LastPass last)
      : scene_(scene),
        eos_{scene.gamma},
        smoothing_(smoothing),
        threads_(std::move(threads)),
        left_(left_end(scene)),
        right_(right_end(scene)),
        pass_(std::move(pass)),
        switch_(std::move(alpha_switch)),
        s_(std::move(state)),
        restored_(std::move(last)),
        time_(time),
        step_(step) {
    const std::size_t n = s_.size();
    frozen_left_ = left_.frozen(scene);
    frozen_right_ = right_.frozen(scene);
    if (left_.confines()) x_lowest_ = scene.xmin;
    if (right_.confines()) x_highest_ = scene.xmax;
    if (frozen_left_ + frozen_right_ >= n)
      throw ConfigError("the frozen ends hold all " + std::to_string(n) + " particles");
    if (s_.omega.size() != n) s_.omega.assign(n, 1.0);
    s_.p.resize(n);  // state() fills them
    s_.cs.resize(n);
    for (std::size_t i = 1; i < n; ++i)
      if (!(s_.x[i] >= s_.x[i - 1])) throw InputError("snapshot", i + 1, "particles are not sorted by x");
    rates_.resize(n);
    pass_->init(s_);
    if (switch_) {
      // A switch reads div v per particle, on a new run and a restart
      // alike: the scheme table must pair it with a pass that keeps it
      // (VelocityDivergence::keep), which init() sized.
      if (pass_->outputs().div_v.size() != n) throw std::logic_error("a viscosity switch on a pass that keeps no div v");
      switch_->init(s_);
    } else {
      s_.alpha.clear();  // another scheme's: no pair reads it
    }
  }

  // A restart takes the last pass of the run it continues; a new run (or
  // a restart with another scheme) makes its own.
  void prepare() override {
    if (!restore_last_pass()) {
      compute_forces(max_h());
      if (switch_) switch_->start_run(context(), pass_->outputs());
    }
    thermodynamics_due_ = true;
    // The second buffer gets its shape once; from here on each step writes
    // every field of one from the other (step()). p, cs and m have no
    // second buffer and stay with the current state: no step reads p and
    // cs, and m changes only when a step sorts the particles, which keeps
    // the old order's copy for last_good() (permute()).
    previous_ = s_;
    previous_.p = std::vector<double>();  // not `= {}`, which keeps the capacity
    previous_.cs = std::vector<double>();
    previous_.m = std::vector<double>();
    previous_rates_ = rates_;
  }

  void save_last_pass(LastPass& into) const override {
    into.rates.dv_dt = rates_.dv_dt;
    into.rates.du_dt = rates_.du_dt;
    if constexpr (Smoothing::kAdaptive)
      into.rates.dh_dt = rates_.dh_dt;
    else
      into.rates.dh_dt.clear();
    save_pass_scalars(into);
  }

  void with_last_pass(const std::function<void(const LastPass&)>& use) override {
    LastPass lent;
    // The rates move into `lent` and back, also if `use` throws.
    struct Lend {
      Rates& own;
      Rates& lent;
      Lend(Rates& own_rates, Rates& lent_rates) : own(own_rates), lent(lent_rates) { swap_rates(); }
      ~Lend() { swap_rates(); }
      void swap_rates() {
        own.dv_dt.swap(lent.dv_dt);
        own.du_dt.swap(lent.du_dt);
        if constexpr (Smoothing::kAdaptive) own.dh_dt.swap(lent.dh_dt);
      }
    } lend(rates_, lent.rates);
    save_pass_scalars(lent);
    use(lent);
  }

  double allowed_dt() const override { return dt_allowed_; }
  double dt_min() const override { return scene_.dt_min; }

  void step(double t_next) override {
    const auto started = std::chrono::steady_clock::now();
    const double dt = t_next - time_;
    const auto [first, last] = moving_range();
    // Double buffering: the state and rates the step starts from become
    // previous_ (what last_good() gives if the step fails), and the step
    // writes the new state into the other buffer, so no step copies the
    // whole state.
    std::swap(s_, previous_);
    s_.p.swap(previous_.p);
    s_.cs.swap(previous_.cs);
    s_.m.swap(previous_.m);
    if (!previous_.m.empty()) previous_.m = std::vector<double>();  // the step before sorted
    std::swap(rates_, previous_rates_);
    previous_time_ = time_;
    previous_step_ = step_;
    previous_dt_allowed_ = dt_allowed_;
    previous_boundary_force_ = boundary_force_;
    if (switch_) switch_->save(previous_history_);
    predictor_rates_ = &previous_rates_;
    // The first kick and the drift; in the same pass, the Newton-Raphson
    // solve for h gets its start, h + dt dh/dt, which it then corrects with
    // a single density sum for most particles. Every field the step reads
    // before writing it comes from the previous buffer: all of a frozen
    // particle's, and a moving one's alpha (its rho, Omega, p and cs are
    // written before they are read).
    const ParticleState& from = previous_;
    // Blocks of moving particles vectorised (step_blocks.hpp), the rest
    // (frozen particles, the last short block) one by one.
    auto one = [&](std::size_t i) __attribute__((always_inline)) {
      if (i >= first && i < last) [[likely]] {
        Leapfrog::kick_drift(from, previous_rates_, s_, i, dt);
        if constexpr (Smoothing::kAdaptive)
          s_.h[i] = Smoothing::predict(from.h[i], dt, previous_rates_.dh_dt[i]);
        else
          s_.h[i] = from.h[i];
        return;
      }
      s_.x[i] = from.x[i];
      s_.v[i] = from.v[i];
      s_.u[i] = from.u[i];
      s_.h[i] = from.h[i];
      s_.rho[i] = from.rho[i];
      s_.omega[i] = from.omega[i];
    };
    // In the same pass, the largest new h (for the ghost layer's width) and,
    // unless a periodic end wraps x first, wrap_and_sort's order check:
    // each block checks its own particles, the joints between blocks are
    // checked after (order_joints).
    const bool wraps = left_.wraps() || right_.wraps();
    const std::size_t n = s_.size();
    Drifted drifted = threads_.parallel_reduce(
        0, (n + kStepBlock - 1) / kStepBlock, Drifted{},
        [&](std::size_t block, Drifted& d) __attribute__((always_inline)) {
          const std::size_t i0 = block * kStepBlock, i1 = std::min(n, i0 + kStepBlock);
          if (switch_) std::copy(from.alpha.begin() + i0, from.alpha.begin() + i1, s_.alpha.begin() + i0);
          if (i1 - i0 < kStepBlock || i0 < first || i1 > last) {
            for (std::size_t i = i0; i < i1; ++i) {
              one(i);
              d.h_max = std::max(d.h_max, s_.h[i]);
            }
            if (!wraps) d.order.scan(s_.x, i0, i1, i0 + 1);
            return;
          }
          const Rates& r = previous_rates_;
          const double bad = kick_drift_block({.x = &from.x[i0],
                                               .v = &from.v[i0],
                                               .u = &from.u[i0],
                                               .h = &from.h[i0],
                                               .dv_dt = &r.dv_dt[i0],
                                               .du_dt = &r.du_dt[i0],
                                               .dh_dt = Smoothing::kAdaptive ? &r.dh_dt[i0] : nullptr,
                                               .x_out = &s_.x[i0],
                                               .v_out = &s_.v[i0],
                                               .u_out = &s_.u[i0],
                                               .h_out = &s_.h[i0]},
                                              dt, d.h_max);
          if (bad != 0.0 && !wraps) d.order.scan(s_.x, i0, i1, i0 + 1);
        },
        [](Drifted a, Drifted b) { return Drifted{std::max(a.h_max, b.h_max), a.order.merged(b.order)}; });
    boundary_impulse_ += 0.5 * dt * boundary_force_;
    ++step_;
    time_ = t_next;
    if (wraps) {
      wrap_and_sort(std::nullopt);
    } else {
      order_joints(drifted.order);
      wrap_and_sort(drifted.order);
    }
    predict_dt_ = dt;
    compute_forces(drifted.h_max);
    if (switch_) {
      TermContext ctx = context();
      switch_->end_step(dt, ctx, pass_->outputs());
    }
    // The second kick and the step's validation in one pass. No step reads
    // p and cs of the final u (the force pass takes them at the predicted
    // u), so they are computed when the state is asked for.
    const std::size_t moving_blocks = (last - first + kStepBlock - 1) / kStepBlock;
    const std::size_t bad = threads_.parallel_reduce(
        0, moving_blocks, kNoParticle,
        [&](std::size_t block, std::size_t& first_bad) __attribute__((always_inline)) {
          // A whole block kicked and checked at once (step_blocks.hpp); the
          // last, short one kicked here. A block with a bad particle is
          // searched for it, not kicked again.
          const std::size_t i0 = first + block * kStepBlock, i1 = std::min(last, i0 + kStepBlock);
          const bool whole = i1 - i0 == kStepBlock;
          if (whole && kick_block({.v = &s_.v[i0],
                                   .u = &s_.u[i0],
                                   .dv_dt = &rates_.dv_dt[i0],
                                   .du_dt = &rates_.du_dt[i0],
                                   .x = &s_.x[i0],
                                   .rho = &s_.rho[i0],
                                   .x_lowest = x_lowest_,
                                   .x_highest = x_highest_},
                                  dt) == 0.0)
            return;
          for (std::size_t i = i0; i < i1; ++i) {
            if (!whole) Leapfrog::kick(s_, rates_, i, dt);
            if (problem(i) != Problem::kNone) first_bad = std::min(first_bad, i);
          }
        },
        [](std::size_t a, std::size_t b) { return std::min(a, b); });
    thermodynamics_due_ = true;
    boundary_impulse_ += 0.5 * dt * boundary_force_;
    predict_dt_ = 0.0;
    threads_.after_step(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    if (bad != kNoParticle) check(bad);
  }

  SavedStep last_good() const override {
    SavedStep good{previous_, {}, previous_time_, previous_step_};
    if (good.state.m.empty()) good.state.m = s_.m;  // the order did not change
    good.state.p.resize(good.state.size());
    good.state.cs.resize(good.state.size());
    finish_thermodynamics(good.state);
    good.pass.rates = previous_rates_;
    if constexpr (!Smoothing::kAdaptive) good.pass.rates.dh_dt.clear();
    good.pass.div_v = previous_history_.div_v;
    good.pass.dt_allowed = previous_dt_allowed_;
    good.pass.boundary_force = previous_boundary_force_;
    return good;
  }

  // p and cs of the final u, computed on the first call after a step.
  const ParticleState& state() const override {
    if (thermodynamics_due_) {
      // s_ is not const: the object is not, and only p and cs change,
      // which no step reads.
      finish_thermodynamics(const_cast<ParticleState&>(s_));
      thermodynamics_due_ = false;
    }
    return s_;
  }
  double time() const override { return time_; }
  long step_count() const override { return step_; }
  long steps_on_one_thread() const override { return threads_.steps_on_one(); }
  Totals totals() const override { return totals_of(s_); }
  double boundary_impulse() const override { return boundary_impulse_; }
  std::pair<std::size_t, std::size_t> moving_range() const override {
    return {frozen_left_, s_.size() - frozen_right_};
  }

 private:
  TermContext context() {
    const auto [first, last] = moving_range();
    return TermContext{s_, rates_, fluid_, first, last};
  }

  // Takes restored_ if it holds all this scheme reads; false otherwise.
  bool restore_last_pass() {
    LastPass last = std::move(restored_);
    const std::size_t n = s_.size();
    const bool rates = last.rates.dv_dt.size() == n && last.rates.du_dt.size() == n &&
                       (!Smoothing::kAdaptive || last.rates.dh_dt.size() == n);
    if (!rates || !(last.dt_allowed > 0.0) || !std::isfinite(last.dt_allowed)) return false;
    if (switch_ && !switch_->restore(last, n)) return false;
    rates_.dv_dt = std::move(last.rates.dv_dt);
    rates_.du_dt = std::move(last.rates.du_dt);
    if constexpr (Smoothing::kAdaptive) rates_.dh_dt = std::move(last.rates.dh_dt);
    dt_allowed_ = last.dt_allowed;
    boundary_force_ = last.boundary_force;
    return true;
  }

  // What a last pass holds besides the rates.
  void save_pass_scalars(LastPass& into) const {
    into.div_v.clear();
    if (switch_) switch_->save(into);
    into.dt_allowed = dt_allowed_;
    into.boundary_force = boundary_force_;
  }

  [[noreturn]] void fail(const std::string& what, std::size_t particle) const {
    std::ostringstream msg;
    msg << "step " << step_ << ", t = " << format_double(time_) << ", particle " << particle << " at x = "
        << format_double(s_.x[particle]) << ": " << what;
    throw PhysicsError(msg.str(), step_, time_, static_cast<long>(particle));
  }

  // The first particle whose x is not finite, and the first below the one
  // before it.
  struct FirstBad {
    std::size_t not_finite = kNoParticle, unsorted = kNoParticle;
    // Folds in x[i0, i1): a position that is not finite, and from `from`
    // on, one below the position before it.
    void scan(const std::vector<double>& x, std::size_t i0, std::size_t i1, std::size_t from) noexcept {
      for (std::size_t i = i0; i < i1; ++i) {
        if (!std::isfinite(x[i])) not_finite = std::min(not_finite, i);
        if (i >= from && !(x[i] >= x[i - 1])) unsorted = std::min(unsorted, i);
      }
    }
    FirstBad merged(const FirstBad& o) const noexcept {
      return {std::min(not_finite, o.not_finite), std::min(unsorted, o.unsorted)};
    }
  };
  // What the drift's pass found: the largest new h, the order check.
  struct Drifted {
    double h_max = 0.0;
    FirstBad order;
  };
  // Periodic ends bring the particles that left the box back into it; then
  // a failed order check sorts them. `checked`: the check already made of
  // these positions (no end wraps), else none.
  void wrap_and_sort(std::optional<FirstBad> checked);
  // The order check between blocks of kStepBlock, whose own particles the
  // drift's pass checked, folded into `order`.
  void order_joints(FirstBad& order) const {
    for (std::size_t i = kStepBlock; i < s_.size(); i += kStepBlock)
      if (!(s_.x[i] >= s_.x[i - 1])) {
        order.unsorted = std::min(order.unsorted, i);
        break;
      }
  }
  void permute(const std::vector<std::size_t>& order);
  double max_h() const {
    return threads_.parallel_reduce(
        0, s_.size(), 0.0,
        [&](std::size_t i, double& h_max) __attribute__((always_inline)) { h_max = std::max(h_max, s_.h[i]); },
        [](double a, double b) { return std::max(a, b); });
  }
  void build_fluid(double width);
  double compute_density();
  double solve_density_in_layer(double h_max_start);
  void fill_fluid();
  void collect_reaction();
  // h_max_start: the largest h the density solve starts from.
  void compute_forces(double h_max_start);

  // p and cs from the final u of a step: the equation of state's, or
  // the smoothed pressure when the force reads that.
  void finish_thermodynamics(ParticleState& s) const {
    if (pass_->smoothed_pressure()) {
      smoothed_pressure_of(s);
      return;
    }
    threads_.parallel_for(0, s.size(), [&](std::size_t i) __attribute__((always_inline)) {
      s.p[i] = eos_.pressure(s.rho[i], s.u[i]);
      s.cs[i] = eos_.sound_speed(s.rho[i], s.p[i]);
    });
  }
  void smooth_pressure(Fluid& f, std::size_t count) const;
  void smoothed_pressure_of(ParticleState& s) const;

  // The checks of every step (none in the pair loop): problem() in the
  // step's last pass, check() to name it for the first bad particle.
  enum class Problem { kNone, kNotFinite, kNegativeU, kBadDensity, kThroughWall };
  Problem problem(std::size_t i) const {
    if (!std::isfinite(s_.x[i]) || !std::isfinite(s_.v[i])) return Problem::kNotFinite;
    if (!(s_.u[i] >= 0.0)) return Problem::kNegativeU;
    if (!(s_.rho[i] > 0.0) || !std::isfinite(s_.rho[i])) return Problem::kBadDensity;
    if (s_.x[i] < x_lowest_ || s_.x[i] > x_highest_) return Problem::kThroughWall;
    return Problem::kNone;
  }
  void check(std::size_t i) const {
    switch (problem(i)) {
      case Problem::kNone:
        return;
      case Problem::kNotFinite:
        fail("position or velocity is not finite", i);
      case Problem::kNegativeU:
        fail("negative internal energy u = " + format_double(s_.u[i]), i);
      case Problem::kBadDensity:
        fail("density " + format_double(s_.rho[i]), i);
      case Problem::kThroughWall:
        fail("a particle left through the wall", i);
    }
  }

  SceneParams scene_;
  IdealGas eos_;
  Smoothing smoothing_;
  Threads threads_;
  const BoundaryEnd& left_;
  const BoundaryEnd& right_;
  std::unique_ptr<ForcePass> pass_;
  std::unique_ptr<AlphaSwitch> switch_;  // none without a viscosity switch
  ParticleState s_;
  LastPass restored_;  // a restart's, until prepare() takes it
  Rates rates_;
  // The other buffer of the state and rates: the step before's, kept for
  // last_good() (step()); with that step's time, step count, pass scalars
  // and switch history.
  ParticleState previous_;
  Rates previous_rates_;
  double previous_time_ = 0.0;
  long previous_step_ = 0;
  double previous_dt_allowed_ = 0.0, previous_boundary_force_ = 0.0;
  LastPass previous_history_;  // div_v of a switch that keeps it
  // The rates the predictor of fill_fluid() reads: the step's first, or
  // their sorted copy when particles changed order.
  const Rates* predictor_rates_ = &rates_;
  Rates sorted_rates_;
  mutable bool thermodynamics_due_ = true;
  Fluid fluid_{Kernel::kSupport};
  // Where fluid_.m's real part holds s_.m (its first real index), or
  // kNoParticle when it does not (build_fluid, permute).
  std::size_t fluid_masses_at_ = kNoParticle;
  double time_;
  long step_;
  double predict_dt_ = 0.0;        // dt of the step whose forces are being computed
  double boundary_force_ = 0.0;    // force of walls and frozen ends, now
  double boundary_impulse_ = 0.0;  // its time integral since the start
  double dt_allowed_ = 0.0;
  std::size_t frozen_left_ = 0, frozen_right_ = 0;
  // Where the ends stop moving particles (walls), else no bound.
  double x_lowest_ = -std::numeric_limits<double>::infinity();
  double x_highest_ = std::numeric_limits<double>::infinity();
};

}  // namespace sphtube

#include "scheme/sph_scheme_impl.hpp"
