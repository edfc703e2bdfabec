#include "server/deploy/paced_clock.h"

#include "server/deploy/monotonic_clock.h"

namespace locomod::deploy {

void PacedClock::start() { wall0_ = monotonic_now_s(); }

void PacedClock::sleep_until_step(int64_t k) const { monotonic_sleep_until(wall0_ + k * wall_period_s_); }

void PacedClock::sleep_one_period() const { monotonic_sleep_until(monotonic_now_s() + wall_period_s_); }

double PacedClock::simulated_since_start() const { return (monotonic_now_s() - wall0_) * speed_; }

}  // namespace locomod::deploy
