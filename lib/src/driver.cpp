// The driver: steps a simulation to its end time, landing on each output
// time, keeping the last good state, and timing the run. It knows neither
// the scheme nor the integrator, only the Simulation interface.
#include <charconv>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "sphtube/error.hpp"
#include "sphtube/numbers.hpp"
#include "sphtube/simulation.hpp"

namespace sphtube {
namespace {

// t rounded to 15 significant digits, which a double always holds exactly
// enough to read back as the same decimal.
double snap_to_decimal(double t) {
  constexpr int kDigits = 15;
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, t, std::chars_format::general, kDigits);
  return ec == std::errc() ? parse_double(std::string_view(text, static_cast<std::size_t>(end - text))).value_or(t) : t;
}

}  // namespace

Totals totals_of(const ParticleState& s) {
  Totals t;
  for (std::size_t i = 0; i < s.size(); ++i) {
    t.mass += s.m[i];
    t.momentum += s.m[i] * s.v[i];
    t.abs_momentum += s.m[i] * std::abs(s.v[i]);
    t.energy += s.m[i] * (0.5 * s.v[i] * s.v[i] + s.u[i]);
  }
  return t;
}

RunReport run(Simulation& sim, const RunOptions& opts) {
  RunReport report;
  const auto& params_n = sim.state().size();
  sim.prepare();
  report.initial = sim.totals();
  // Output times: every `every` after the start, and t_end.
  std::vector<double> outputs;
  if (opts.every > 0.0) {
    for (long k = 1;; ++k) {
      // The decimal multiple: 0.15, not the 0.15000000000000002 of 3 * 0.05.
      const double t = snap_to_decimal(sim.time() + static_cast<double>(k) * opts.every);
      // Times within a relative 1e-9 of t_end are t_end itself.
      if (t >= opts.t_end * (1.0 - 1e-9)) break;
      outputs.push_back(t);
    }
  }
  outputs.push_back(opts.t_end);
  const auto start = std::chrono::steady_clock::now();
  const long first_step = sim.step_count();
  // A failed run hands on the last state that passed every check: the one
  // the failed step started from, or the current one when the driver
  // itself stops before a step.
  auto fail_with = [&](SavedStep good) {
    if (opts.on_failure) opts.on_failure(good.state, good.pass, good.time, good.step);
  };
  for (const double t_out : outputs) {
    while (sim.time() < t_out) {
      if (opts.stop_requested && opts.stop_requested()) {
        report.interrupted = true;
        break;
      }
      double dt = sim.allowed_dt();
      const double remaining = t_out - sim.time();
      // Land exactly on the output time; avoid a sliver step after a
      // nearly full one by splitting the last two evenly.
      if (dt >= remaining) {
        dt = remaining;
      } else if (dt > 0.5 * remaining) {
        dt = 0.5 * remaining;
      }
      if (!(dt >= sim.dt_min())) {
        SavedStep now{sim.state(), {}, sim.time(), sim.step_count()};
        sim.save_last_pass(now.pass);
        fail_with(std::move(now));
        throw PhysicsError("step " + std::to_string(sim.step_count()) + ", t = " + format_double(sim.time()) +
                               ": the time step collapsed to " + format_double(dt),
                           sim.step_count(), sim.time(), -1);
      }
      try {
        sim.step(dt == remaining ? t_out : sim.time() + dt);
      } catch (const PhysicsError&) {
        fail_with(sim.last_good());
        throw;
      }
      if (opts.on_step) opts.on_step(sim.time(), sim.step_count());
    }
    if (report.interrupted) break;
    if (opts.on_output) opts.on_output(sim.state(), sim.time(), sim.step_count());
  }
  const auto stop = std::chrono::steady_clock::now();
  report.steps = sim.step_count() - first_step;
  report.wall_seconds = std::chrono::duration<double>(stop - start).count();
  report.ns_per_particle_step =
      report.steps > 0 ? report.wall_seconds * 1e9 / (static_cast<double>(report.steps) * static_cast<double>(params_n))
                       : 0.0;
  report.final = sim.totals();
  return report;
}

}  // namespace sphtube
