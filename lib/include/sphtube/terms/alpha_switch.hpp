// A viscosity switch: each particle's alpha (ParticleState::alpha), evolved
// once per step from what the force pass leaves (PassOutputs, term.hpp).
// A switch reads no pair itself, so it is chosen at run time: it adds no
// pair loop to compile, and a switch that needs only div v runs on the same
// pass as Morris & Monaghan's. The scheme table (scheme_table.hpp) pairs
// each switch with the pass terms it reads.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "sphtube/terms/term.hpp"

namespace sphtube {

class AlphaSwitch {
 public:
  AlphaSwitch(double alpha_max, double alpha_min) : alpha_max_(alpha_max), alpha_min_(alpha_min) {}
  virtual ~AlphaSwitch() = default;

  // alpha = alpha_max where the state has none (a new run), where the
  // initial jump needs it; it decays within a few h / cs elsewhere.
  void init(ParticleState& s) const {
    if (s.alpha.size() != s.size()) s.alpha.assign(s.size(), alpha_max_);
  }
  // After the first force pass, and after each step's.
  virtual void start_run(const TermContext&, const PassOutputs&) {}
  virtual void end_step(double dt, TermContext& ctx, const PassOutputs& out) = 0;
  // The history a restart needs, into and out of a snapshot's last pass
  // (state.hpp); restore() is false, and changes nothing, when `last` lacks
  // it for n particles.
  virtual void save(LastPass&) const {}
  virtual bool restore(const LastPass&, std::size_t) { return true; }
  // Per-particle history the switch keeps (for the sort that restores x order).
  virtual void for_each_array(const std::function<void(std::vector<double>&)>&) {}

  double alpha_max() const noexcept { return alpha_max_; }
  double alpha_min() const noexcept { return alpha_min_; }

 private:
  double alpha_max_, alpha_min_;
};

// A switch driven by d(div v)/dt, taken as the change of div v over the
// step: it keeps the div v of the step before as its history.
class DivergenceRateSwitch : public AlphaSwitch {
 public:
  using AlphaSwitch::AlphaSwitch;
  void start_run(const TermContext&, const PassOutputs& out) override { remember(out); }
  void for_each_array(const std::function<void(std::vector<double>&)>& fn) override { fn(div_v_previous_); }
  void save(LastPass& into) const override { into.div_v = div_v_previous_; }
  bool restore(const LastPass& last, std::size_t n) override {
    if (last.div_v.size() != n) return false;
    div_v_previous_ = last.div_v;
    return true;
  }

  // div v of the step before (set by the tests)
  std::vector<double>& div_v_previous() noexcept { return div_v_previous_; }

 protected:
  double div_v_rate(const PassOutputs& out, std::size_t i, double dt) const noexcept {
    return dt > 0.0 ? (out.div_v[i] - div_v_previous_[i]) / dt : 0.0;
  }
  void remember(const PassOutputs& out) { div_v_previous_.assign(out.div_v.begin(), out.div_v.end()); }

 private:
  std::vector<double> div_v_previous_;
};

}  // namespace sphtube
