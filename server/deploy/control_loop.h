// The pacing of `locomod run`: a system stepped at a fixed period on a robot link's clock,
// with the lateness, compute time and deadline misses of every step measured.
#pragma once

#include <functional>

#include "server/deploy/robot_link.h"
#include "server/deploy/runtime_report.h"

namespace locomod::deploy {

/// What a ControlLoop steps: a hand-over (preparing) polled on the wall clock, then paced steps
/// until it has stopped.
class SteppedSystem {
 public:
  virtual ~SteppedSystem() = default;
  virtual void step(double now_s) = 0;
  virtual bool preparing() const = 0;
  virtual bool stopped() const = 0;
  /// Asked once when keep_going() turns false (Ctrl-C): the system stops as it stops itself.
  virtual void request_stop() = 0;
};

/// Steps a system at `period_s` on the link's clock into `timing`. A step that woke late plus
/// its compute beyond the period is a miss; periods slept through in a stall count as misses
/// and are skipped, not raced through.
class ControlLoop {
 public:
  ControlLoop(RobotLink& link, double period_s, LoopTiming& timing) : link_(link), period_s_(period_s), timing_(timing) {}
  /// Until the system stopped or the link closed; keep_going is asked every step, tick is called
  /// about once a wall second. False when the link closed or its clock stopped.
  bool run(SteppedSystem& system, const std::function<bool()>& keep_going, const std::function<void()>& tick);

 private:
  /// The hand-over: a simulator's clock may wait for the controller's start, so the wall clock paces it.
  void hand_over(SteppedSystem& system);
  /// One paced step; false when the link's sleep fails.
  bool paced_step(SteppedSystem& system);
  void check_stop(SteppedSystem& system);
  void maybe_tick();

  RobotLink& link_;
  double period_s_;
  LoopTiming& timing_;
  double next_ = 0;
  double last_tick_ = 0;
  int64_t steps_ = 0, steps_at_tick_ = 0;
  bool stop_requested_ = false;
  const std::function<bool()>* keep_going_ = nullptr;
  const std::function<void()>* tick_ = nullptr;
};

}  // namespace locomod::deploy
