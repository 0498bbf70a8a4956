#include "run/thread_choice.hpp"

#include <algorithm>

#include "parallel/thread_pinning.hpp"

namespace sedsph {

namespace {
/// Steps left out before the first timing: the first steps allocate and fill the caches.
constexpr long kWarmupSteps = 5;
/// A timed window lasts at least this many steps (it spans a sort and some list rebuilds) ...
constexpr long kWindowSteps = 20;
/// ... and at least this long, s, so that a timer tick or a page fault weighs little ...
constexpr double kWindowSeconds = 0.3;
/// ... unless it has taken this long, s, and this many steps: on a loaded machine a step on two threads
/// can take a tenth of a second, and the trial should not cost seconds.
constexpr double kWindowMaxSeconds = 1.0;
constexpr long kWindowMinSteps = 3;
/// A trial ends early once its steps take this many times those of the count in use. Dimensionless.
constexpr double kHopeless = 2.0;
/// Wall time between two trials, s: the trial of the slower count costs at most one window in this. It
/// doubles after each trial that changed nothing, up to kLongestStaySeconds, and starts over after a change.
constexpr double kStaySeconds = 15.0;
constexpr double kLongestStaySeconds = 120.0;
/// A stay ends early, with a new trial, when a window of its steps takes this many times as long per step
/// as the count in use did when chosen (another process has come: the other count may now be faster).
/// Dimensionless.
constexpr double kSlowdown = 1.5;
/// The other count replaces the one in use only if it is faster by this fraction (noise). Dimensionless.
constexpr double kSwitchMargin = 0.03;
}  // namespace

ThreadChoice::ThreadChoice(int most, bool fixed) : counts_{most < 1 ? 1 : most, 1}, fixed_(fixed || most <= 1) {
  use(0);
}

void ThreadChoice::use(int k) {
  current_ = k;
  setTeam(counts_[k]);
}

void ThreadChoice::startWindow(Phase phase) {
  phase_ = phase;
  windowSteps_ = recentSteps_ = 0;
  windowSeconds_ = recentSeconds_ = 0.0;
}

void ThreadChoice::stepDone(double seconds) {
  ++steps_[current_];
  if (fixed_) return;
  ++windowSteps_;
  windowSeconds_ += seconds;
  const bool windowFull = (windowSteps_ >= kWindowSteps && windowSeconds_ >= kWindowSeconds) ||
                          (windowSteps_ >= kWindowMinSteps && windowSeconds_ >= kWindowMaxSeconds);
  const double perStep = windowSeconds_ / static_cast<double>(windowSteps_);
  switch (phase_) {
    case Phase::kWarmup:
      if (windowSteps_ >= kWarmupSteps) startWindow(Phase::kTimeCurrent);
      break;
    case Phase::kTimeCurrent:
      if (!windowFull) break;
      perStepCurrent_ = perStep;
      use(1 - current_);
      startWindow(Phase::kTimeOther);
      break;
    case Phase::kTimeOther: {
      const bool hopeless = windowSteps_ >= kWindowMinSteps && perStep > kHopeless * perStepCurrent_;
      if (!windowFull && !hopeless) break;
      const bool faster = perStep < (1.0 - kSwitchMargin) * perStepCurrent_;
      if (!faster) use(1 - current_);  // back to the count in use
      stay_ = faster ? kStaySeconds : std::clamp(2.0 * stay_, kStaySeconds, kLongestStaySeconds);
      reference_ = faster ? perStep : perStepCurrent_;
      startWindow(Phase::kStay);
      break;
    }
    case Phase::kStay:
      ++recentSteps_;
      recentSeconds_ += seconds;
      if (windowSeconds_ >= stay_) {
        startWindow(Phase::kTimeCurrent);
      } else if ((recentSteps_ >= kWindowSteps && recentSeconds_ >= kWindowSeconds) ||
                 (recentSteps_ >= kWindowMinSteps && recentSeconds_ >= kWindowMaxSeconds)) {
        const bool slowed = recentSeconds_ > kSlowdown * reference_ * static_cast<double>(recentSteps_);
        recentSteps_ = 0;
        recentSeconds_ = 0.0;
        if (slowed) startWindow(Phase::kTimeCurrent);
      }
      break;
  }
}

}  // namespace sedsph
