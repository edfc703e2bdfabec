// Simulated time paced against the wall clock: `locomod sim-robot --speed` runs a simulated
// second in 1/speed wall seconds.
#pragma once

#include <cstdint>

namespace locomod::deploy {

/// Steps of `dt` simulated seconds, each `dt / speed` wall seconds long (CLOCK_MONOTONIC).
class PacedClock {
 public:
  PacedClock(double dt, double speed) : wall_period_s_(dt / speed), speed_(speed) {}
  /// Step 0 begins now.
  void start();
  /// Sleeps until step `k` is due (late steps do not sleep: the clock does not drift).
  void sleep_until_step(int64_t k) const;
  /// Sleeps one period from now (a wait that has no step count).
  void sleep_one_period() const;
  /// Simulated seconds since start().
  double simulated_since_start() const;
  double wall_period_s() const { return wall_period_s_; }

 private:
  double wall_period_s_, speed_;
  double wall0_ = 0;
};

}  // namespace locomod::deploy
