// Whether a run's next step goes on all its threads or on one.
//
// A step gives the same bits on any number of threads (parallel.hpp), so
// the run may take whichever is faster, and only measurement can say
// which: two threads lose to one where the other core is busy (0.88x on
// Sod at n = 7200, docs/BENCHMARKS.md) and where a step is too short to
// share (a few hundred particles), and win 1.3x to 1.8x on two free cores.
// The run times its own steps (wall time: what a user waits for) in turns
// of kTurnSeconds: a trial is four turns, one thread, all, one, all, so
// that a change of the step's cost along the run falls on both alike (and
// a run shorter than a turn, too small to share, stays on one); then
// the faster is held for 16 trials' time, doubling to 64 while trials
// agree: the trials' turns on the slower choice are 3% of the time at
// first and under 1% at the longest hold. A turn of
// the hold much slower than the trial measured starts a trial at once
// (another program took a core).
//
// A turn must be long beside the scheduler's slices: on two cores shared
// with a busy program, all threads run fast for as long as both have a
// core and then wait a whole slice for the one that lost it; the 1 ms
// turns first tried took the fast moments for the rule and chose all
// threads, whose steps then took 2.2 ms against one thread's 0.3 ms
// (Sod, n = 7200).
#pragma once

#include <array>

namespace sphtube {

class ThreadChoice {
 public:
  // A turn lasts at least this long and this many steps.
  static constexpr double kTurnSeconds = 0.02;
  static constexpr long kTurnSteps = 2;
  static constexpr int kTrialTurns = 4;
  static_assert(kTrialTurns % 2 == 0, "a trial's turns alternate, as many on one thread as on all");
  // The hold's length in trials' time: the first after a change of choice,
  // and the longest.
  static constexpr double kFirstHold = 16.0;
  static constexpr double kLongestHold = 64.0;
  // All threads are taken only if they are this much faster: a tie goes
  // to one thread, which leaves the machine a core.
  static constexpr double kAllMustTake = 0.95;
  // A held turn this much slower per step than the trial's starts a trial.
  static constexpr double kSlowerByFar = 1.5;

  // Whether the next step goes on all threads.
  bool all() const noexcept { return all_; }
  // The wall time of the step just done, on all() threads.
  void after_step(double seconds) noexcept;
  long steps_on_one() const noexcept { return steps_on_one_; }

 private:
  void start_trial() noexcept;
  void end_trial() noexcept;

  bool all_ = false;
  long steps_on_one_ = 0;
  double turn_seconds_ = 0.0;
  long turn_steps_ = 0;
  int trial_turns_left_ = kTrialTurns;
  std::array<double, 2> trial_per_step_{};  // one thread, all: the sum of their turns' means
  double trial_seconds_ = 0.0;
  double held_per_step_ = 0.0;  // the trial's mean per step of the choice held
  double held_seconds_ = 0.0;
  double hold_ = 0.0;  // the current hold's length in trials; 0 before the first trial ends
  bool held_all_ = true;
};

}  // namespace sphtube
