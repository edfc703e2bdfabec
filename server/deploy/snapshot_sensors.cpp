#include "server/deploy/snapshot_sensors.h"

#include <cmath>

namespace locomod::deploy {
namespace {

bool usable(const ImuMessage& m) { return m.orientation.coeffs().allFinite() && m.orientation.norm() > 0.5; }

}  // namespace

uint64_t messages_heard(const std::string& sensor, const SensorSnapshot& s) {
  return sensor == "imu" ? s.imu.count : s.range.count;
}

SensorVerdict judge_sensor(const SensorWatchdog& w, const std::string& sensor, const std::string& label,
                           const SensorSnapshot& s, double now_s) {
  if (sensor == "imu") return w.judge(label, s.imu.count, s.imu.received_s, usable(s.imu.value), now_s);
  return w.judge(label, s.range.count, s.range.received_s, !std::isnan(s.range.value), now_s);
}

}  // namespace locomod::deploy
