// Evolving a particle state: the SPH equations for the scene's scheme, the
// leapfrog integrator and the driver that lands on output times.
#pragma once

#include <functional>
#include <memory>

#include "sphtube/scene.hpp"
#include "sphtube/state.hpp"

namespace sphtube {

struct Totals {
  double mass = 0.0;
  double momentum = 0.0;      // sum m v
  double abs_momentum = 0.0;  // sum m |v|, the scale of momentum round-off
  double energy = 0.0;        // sum m (v^2 / 2 + u)
};

Totals totals_of(const ParticleState& state);

// A state with what its next step reads of the force pass before it, its
// time and step: what a failed run's snapshot holds.
struct SavedStep {
  ParticleState state;
  LastPass pass;
  double time = 0.0;
  long step = 0;
};

class Simulation {
 public:
  virtual ~Simulation() = default;
  // Densities, smoothing lengths, pressures, sound speeds and rates for the
  // current positions (called once before stepping; init uses it alone).
  virtual void prepare() = 0;
  // The time step the stability conditions allow now.
  virtual double allowed_dt() const = 0;
  // A step shorter than this is a collapsed time step.
  virtual double dt_min() const = 0;
  // One kick-drift-kick step to time t_next (exactly). Throws PhysicsError if
  // the state becomes unphysical; the state is then not to be trusted, and
  // last_good() gives the one the step started from.
  virtual void step(double t_next) = 0;
  // After step() threw: the state that step started from, with its last
  // pass, time and step count (kept without a copy per step).
  virtual SavedStep last_good() const = 0;
  virtual const ParticleState& state() const = 0;
  virtual double time() const = 0;
  virtual long step_count() const = 0;
  // Steps that the run's choice of threads put on one of them (ThreadSetting).
  virtual long steps_on_one_thread() const = 0;
  virtual Totals totals() const = 0;
  // The momentum the walls and frozen ends have given the moving particles
  // since the start (the kicks' integral of their force). Total momentum
  // minus this is conserved to round-off.
  virtual double boundary_impulse() const = 0;
  // Index range [first, last) of the particles that move (not frozen).
  virtual std::pair<std::size_t, std::size_t> moving_range() const = 0;
  // What the next step reads of the last force pass (state.hpp), copied
  // into `into`, whose arrays keep their capacity from call to call.
  virtual void save_last_pass(LastPass& into) const = 0;
  // Calls use(last) with what save_last_pass() gives, its rates lent by
  // the simulation for the call instead of copied (an output of a large
  // run holds no second copy of them). The simulation is unchanged after.
  virtual void with_last_pass(const std::function<void(const LastPass&)>& use) = 0;
};

// A run's threads (lib/src/scheme/thread_pool.hpp) for its particle loops:
// `count` of them, and unless `fixed`, each step on all of them or on one,
// whichever the run measures faster as it goes
// (lib/src/scheme/thread_choice.hpp). A count alone is a measured setting
// (sweep's runs are).
struct ThreadSetting {
  ThreadSetting(int threads = 1, bool fixed_threads = false) : count(threads), fixed(fixed_threads) {}  // NOLINT: implicit
  int count;
  bool fixed;
};

// Turns the scene's strings into the scheme's types once (docs/CODING.md, Terms) and
// returns the simulation of `state` starting at `time`, step `step`, using
// `threads` for its loops. A run's numbers depend neither on the machine's
// timing nor on the threads: the pair pass's chunks are fixed by the
// particle count (force_pass.hpp), and one thread gives what all give.
// Given the last pass of the run that left `state` (a snapshot's), prepare()
// takes it instead of a force pass on the state, so that the steps are that
// run's to the last bit; a last pass that lacks what this scheme reads
// (another scheme's, or none) is recomputed.
std::unique_ptr<Simulation> make_simulation(const Scene& scene, ParticleState state, double time, long step,
                                            ThreadSetting threads = {}, LastPass last = {});

struct RunReport {
  long steps = 0;
  double wall_seconds = 0.0;
  double ns_per_particle_step = 0.0;
  Totals initial, final;
  bool interrupted = false;  // stop_requested said so before t_end
};

struct RunOptions {
  double t_end = 0.0;
  double every = 0.0;  // 0: output only at t_end
  // Called with each output state (every `every` and at t_end).
  std::function<void(const ParticleState&, double time, long step)> on_output;
  // Called after each step (for progress reporting); may be empty.
  std::function<void(double time, long step)> on_step;
  // Called with the last good state and its last pass when a step fails,
  // before the PhysicsError is rethrown; may be empty.
  std::function<void(const ParticleState&, const LastPass&, double time, long step)> on_failure;
  // Asked between steps; true stops the run there, with the state of the
  // last completed step and RunReport::interrupted set. May be empty.
  std::function<bool()> stop_requested;
};

// Steps the simulation to opts.t_end, shortening steps to land exactly on
// each output time. On a PhysicsError it first hands the last good state to
// on_failure, then rethrows. Stopped by stop_requested, it returns early
// without an output for the time it had not reached.
RunReport run(Simulation& sim, const RunOptions& opts);

}  // namespace sphtube
