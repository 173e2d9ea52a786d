// The SPH scheme of a 1D ideal gas as a Simulation: density and h, the
// equation of state, the force pass over the scheme's terms, the tube's
// ends (boundary.hpp), and the leapfrog step. One class per kernel and
// smoothing rule; the terms are the force pass's (scheme_table.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>

#include "scheme/force_pass.hpp"
#include "scheme/leapfrog.hpp"
#include "scheme/parallel.hpp"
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
            std::unique_ptr<ForcePass> pass, std::unique_ptr<AlphaSwitch> alpha_switch, int threads,
            LastPass last)
      : scene_(scene),
        eos_{scene.gamma},
        smoothing_(smoothing),
        threads_(threads),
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
    for (std::size_t i = 1; i < n; ++i)
      if (!(s_.x[i] >= s_.x[i - 1])) throw InputError("snapshot", i + 1, "particles are not sorted by x");
    rates_.resize(n);
    pass_->init(s_);
    if (switch_)
      switch_->init(s_);
    else
      s_.alpha.clear();  // another scheme's: no pair reads it
  }

  // A restart takes the last pass of the run it continues; a new run (or
  // a restart with another scheme) makes its own.
  void prepare() override {
    if (!restore_last_pass()) {
      compute_forces();
      if (switch_) switch_->start_run(context(), pass_->outputs());
    }
    threads_.parallel_for(0, s_.size(), [&](std::size_t i) { finish_thermodynamics(i); });
  }

  void save_last_pass(LastPass& into) const override {
    into.rates.dv_dt = rates_.dv_dt;
    into.rates.du_dt = rates_.du_dt;
    if constexpr (Smoothing::kAdaptive)
      into.rates.dh_dt = rates_.dh_dt;
    else
      into.rates.dh_dt.clear();
    into.div_v.clear();
    if (switch_) switch_->save(into);
    into.dt_allowed = dt_allowed_;
    into.boundary_force = boundary_force_;
  }

  double allowed_dt() const override { return dt_allowed_; }
  double dt_min() const override { return scene_.dt_min; }

  void step(double t_next) override {
    const double dt = t_next - time_;
    const auto [first, last] = moving_range();
    // The first kick and the drift; in the same pass, the Newton-Raphson
    // solve for h gets its start, h + dt dh/dt, which it then corrects with
    // a single density sum for most particles.
    threads_.parallel_for(first, last, [&](std::size_t i) __attribute__((always_inline)) {
      Leapfrog::kick_drift(s_, rates_, i, dt);
      if constexpr (Smoothing::kAdaptive) s_.h[i] = Smoothing::predict(s_.h[i], dt, rates_.dh_dt[i]);
    });
    boundary_impulse_ += 0.5 * dt * boundary_force_;
    ++step_;
    time_ = t_next;
    wrap_and_sort();
    predict_dt_ = dt;
    compute_forces();
    if (switch_) {
      TermContext ctx = context();
      switch_->end_step(dt, ctx, pass_->outputs());
    }
    // The second kick, p and cs of the final u, and the step's validation
    // in one pass.
    const std::size_t bad = threads_.parallel_reduce(
        0, s_.size(), kNoParticle,
        [&](std::size_t i, std::size_t& first_bad) __attribute__((always_inline)) {
          const bool moving = i >= first && i < last;
          if (moving) Leapfrog::kick(s_, rates_, i, dt);
          finish_thermodynamics(i);
          if (moving && problem(i) != Problem::kNone) first_bad = std::min(first_bad, i);
        },
        [](std::size_t a, std::size_t b) { return std::min(a, b); });
    boundary_impulse_ += 0.5 * dt * boundary_force_;
    predict_dt_ = 0.0;
    if (bad != kNoParticle) check(bad);
  }

  const ParticleState& state() const override { return s_; }
  double time() const override { return time_; }
  long step_count() const override { return step_; }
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

  [[noreturn]] void fail(const std::string& what, std::size_t particle) const {
    std::ostringstream msg;
    msg << "step " << step_ << ", t = " << format_double(time_) << ", particle " << particle << " at x = "
        << format_double(s_.x[particle]) << ": " << what;
    throw PhysicsError(msg.str(), step_, time_, static_cast<long>(particle));
  }

  void wrap_and_sort();
  void permute(const std::vector<std::size_t>& order);
  double max_h() const {
    return threads_.parallel_reduce(
        0, s_.size(), 0.0, [&](std::size_t i, double& h_max) __attribute__((always_inline)) { h_max = std::max(h_max, s_.h[i]); },
        [](double a, double b) { return std::max(a, b); });
  }
  void build_fluid(double width);
  double compute_density();
  double solve_density_in_layer();
  void fill_fluid();
  void collect_reaction();
  void compute_forces();

  // p and cs from the final u of the step.
  void finish_thermodynamics(std::size_t i) {
    s_.p[i] = eos_.pressure(s_.rho[i], s_.u[i]);
    s_.cs[i] = eos_.sound_speed(s_.rho[i], s_.p[i]);
  }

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
  Fluid fluid_;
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
