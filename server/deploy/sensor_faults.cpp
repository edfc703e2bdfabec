#include "server/deploy/sensor_faults.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/text_number.h"
#include "server/deploy/monotonic_clock.h"

namespace locomod::deploy {

double seconds_of(const std::string& text, const std::string& what) {
  const std::optional<double> v = text_number(text);
  if (!v || *v < 0) throw std::invalid_argument(what + ": '" + text + "' is not a time in seconds");
  return *v;
}

SensorFault parse_sensor_fault(const std::string& text) {
  const size_t sep = text.find('@');
  if (sep == std::string::npos)
    throw std::invalid_argument("fault '" + text + "': expected KIND@FROM[:TO], e.g. silent@3 or imu-nan@3:3.5");
  const std::string kind = text.substr(0, sep), when = text.substr(sep + 1);
  SensorFault f;
  if (kind == "silent") f.kind = SensorFault::Kind::Silent;
  else if (kind == "imu-silent") f.kind = SensorFault::Kind::ImuSilent;
  else if (kind == "range-silent") f.kind = SensorFault::Kind::RangeSilent;
  else if (kind == "imu-nan") f.kind = SensorFault::Kind::ImuNan;
  else throw std::invalid_argument("fault '" + text + "': kind is silent, imu-silent, range-silent or imu-nan");
  const size_t colon = when.find(':');
  f.from_s = seconds_of(when.substr(0, colon), "fault '" + text + "'");
  if (colon != std::string::npos) f.to_s = seconds_of(when.substr(colon + 1), "fault '" + text + "'");
  if (!(f.to_s > f.from_s)) throw std::invalid_argument("fault '" + text + "': it must end after it starts");
  return f;
}

FaultInjector::FaultInjector(std::vector<SensorFault> faults, double period_wall_s)
    : faults_(std::move(faults)), period_wall_s_(period_wall_s) {
  for (const SensorFault& f : faults_) first_fault_s_ = std::min(first_fault_s_, f.from_s);
}

bool FaultInjector::faulty(SensorFault::Kind kind, double t) const {
  for (const SensorFault& f : faults_)
    if (t >= f.from_s && t < f.to_s &&
        (f.kind == kind || (f.kind == SensorFault::Kind::Silent && kind != SensorFault::Kind::ImuNan)))
      return true;
  return false;
}

void FaultInjector::publish(SimLink& link, RobotReadings r, double t) {
  using K = SensorFault::Kind;
  if (faulty(K::ImuNan, t)) r.orientation.coeffs().setConstant(std::numeric_limits<double>::quiet_NaN());
  r.publish_imu = !faulty(K::ImuSilent, t);
  r.publish_range = !faulty(K::RangeSilent, t);
  r.publish_joints = !faulty(K::Silent, t);
  link.publish(r);
}

void FaultInjector::publish_timed(SimLink& link, const RobotReadings& r, double t) {
  const bool fault_now = t >= first_fault_s_ - 1e-9;
  if (fault_now && fault_wall_s_ < 0) {
    const bool silencing = std::any_of(faults_.begin(), faults_.end(), [&](const SensorFault& f) {
      return f.from_s <= t + 1e-9 && f.kind != SensorFault::Kind::ImuNan;
    });
    fault_wall_s_ = silencing && last_publish_wall_s_ > 0 ? last_publish_wall_s_ + period_wall_s_ : monotonic_now_s();
  }
  publish(link, r, t);
  if (!fault_now) last_publish_wall_s_ = monotonic_now_s();
}

}  // namespace locomod::deploy
