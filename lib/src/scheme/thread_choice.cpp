#include "scheme/thread_choice.hpp"

#include <algorithm>

namespace sphtube {

void ThreadChoice::after_step(double seconds) noexcept {
  if (!all_) ++steps_on_one_;
  if (!(seconds >= 0.0)) return;  // no clock gives it; a NaN would stop every hold
  turn_seconds_ += seconds;
  ++turn_steps_;
  if (turn_steps_ < kTurnSteps || turn_seconds_ < kTurnSeconds) return;
  const double per_step = turn_seconds_ / static_cast<double>(turn_steps_);
  const double turn = turn_seconds_;
  turn_seconds_ = 0.0;
  turn_steps_ = 0;
  if (trial_turns_left_ > 0) {
    trial_per_step_[all_ ? 1 : 0] += per_step;
    trial_seconds_ += turn;
    if (--trial_turns_left_ > 0) {
      all_ = !all_;
    } else {
      end_trial();
    }
    return;
  }
  held_seconds_ += turn;
  if (held_seconds_ >= hold_ * trial_seconds_ || per_step > kSlowerByFar * held_per_step_)
    start_trial();
}

void ThreadChoice::start_trial() noexcept {
  all_ = false;
  trial_turns_left_ = kTrialTurns;
  trial_per_step_ = {};
  trial_seconds_ = 0.0;
}

void ThreadChoice::end_trial() noexcept {
  // Each sum holds kTrialTurns / 2 turns' means.
  const bool choice = trial_per_step_[1] < kAllMustTake * trial_per_step_[0];
  const bool first = hold_ == 0.0;
  hold_ = !first && choice == held_all_ ? std::min(2.0 * hold_, kLongestHold) : kFirstHold;
  held_all_ = choice;
  all_ = choice;
  held_per_step_ = trial_per_step_[choice ? 1 : 0] / (kTrialTurns / 2);
  held_seconds_ = 0.0;
}

}  // namespace sphtube
