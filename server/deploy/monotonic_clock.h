// The runtime's wall clock: CLOCK_MONOTONIC, slept on with absolute deadlines so that a late
// step does not shift every later one.
#pragma once

namespace locomod::deploy {

/// Seconds on CLOCK_MONOTONIC (never jumps with the wall time).
double monotonic_now_s();
/// Sleeps until monotonic_now_s() >= t_s (at once when it is past).
void monotonic_sleep_until(double t_s);

}  // namespace locomod::deploy
