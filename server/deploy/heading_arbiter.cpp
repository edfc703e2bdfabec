#include "server/deploy/heading_arbiter.h"

#include "core/attitude.h"

namespace locomod::deploy {

void HeadingArbiter::topic(std::optional<double> yaw) { topic_ = yaw; }

void HeadingArbiter::heading(double yaw) {
  operator_ = yaw;
  follow_ = false;
}

void HeadingArbiter::turn(double by, double yaw_now) { heading(wrap_angle(yaw_now + by)); }

void HeadingArbiter::off() {
  operator_.reset();
  follow_ = false;
}

void HeadingArbiter::follow() { follow_ = true; }

void HeadingArbiter::joystick(std::optional<double> offset) {
  steer_ = offset;
  if (steer_) follow_ = false;  // the stick is the operator: released, it leaves the operator's heading
}

std::optional<double> HeadingArbiter::target(double yaw_now) const {
  if (steer_) return wrap_angle(yaw_now + *steer_);
  return follow_ ? topic_ : operator_;
}

HeadingArbiter::Source HeadingArbiter::source() const {
  if (steer_) return Source::Joystick;
  return follow_ ? Source::Topic : Source::Operator;
}

const char* source_name(HeadingArbiter::Source s) {
  switch (s) {
    case HeadingArbiter::Source::Topic: return "topic";
    case HeadingArbiter::Source::Operator: return "operator";
    case HeadingArbiter::Source::Joystick: return "joystick";
  }
  return "?";
}

}  // namespace locomod::deploy
