#include "server/deploy/control_loop.h"

#include <cmath>

#include "server/deploy/monotonic_clock.h"

namespace locomod::deploy {

bool ControlLoop::run(SteppedSystem& system, const std::function<bool()>& keep_going,
                      const std::function<void()>& tick) {
  keep_going_ = &keep_going;
  tick_ = &tick;
  last_tick_ = monotonic_now_s();
  hand_over(system);
  next_ = link_.now_s() + period_s_;
  while (!system.stopped() && link_.ok()) {
    check_stop(system);
    if (!paced_step(system)) return false;
    maybe_tick();
  }
  return true;
}

void ControlLoop::hand_over(SteppedSystem& system) {
  while (system.preparing() && link_.ok()) {
    check_stop(system);
    system.step(link_.now_s());
    ++steps_;
    if (system.preparing()) monotonic_sleep_until(monotonic_now_s() + period_s_);
    maybe_tick();
  }
}

bool ControlLoop::paced_step(SteppedSystem& system) {
  if (!link_.sleep_until(next_)) return false;
  const double woke = link_.now_s();
  const double began = monotonic_now_s();
  system.step(woke);
  ++steps_;
  const double spent = monotonic_now_s() - began;
  timing_.lateness.add(woke - next_);
  timing_.compute.add(spent);
  if (woke - next_ + spent > period_s_) ++timing_.misses;
  next_ += period_s_;
  const double behind = std::floor((link_.now_s() - next_) / period_s_);
  if (behind >= 1) {
    timing_.misses += static_cast<int64_t>(behind);
    next_ += behind * period_s_;
  }
  return true;
}

void ControlLoop::check_stop(SteppedSystem& system) {
  if (stop_requested_ || (*keep_going_)()) return;
  system.request_stop();
  stop_requested_ = true;
}

void ControlLoop::maybe_tick() {
  const double now = monotonic_now_s();
  if (now < last_tick_ + 1.0) return;
  timing_.rate_hz = double(steps_ - steps_at_tick_) / (now - last_tick_);
  last_tick_ = now;
  steps_at_tick_ = steps_;
  (*tick_)();
}

}  // namespace locomod::deploy
