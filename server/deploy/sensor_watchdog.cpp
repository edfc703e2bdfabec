#include "server/deploy/sensor_watchdog.h"

#include <cstdio>

namespace locomod::deploy {

SensorVerdict SensorWatchdog::judge(const std::string& sensor, uint64_t count, double received_s, bool valid,
                                    double now_s) const {
  SensorVerdict v;
  if (count == 0) {
    v.reason = sensor + " never heard from";
    return v;
  }
  if (now_s - received_s > timeout_s_) {
    char text[96];
    std::snprintf(text, sizeof text, " silent for %.3f s (limit %.3f s)", now_s - received_s, timeout_s_);
    v.reason = sensor + text;
    return v;
  }
  if (!valid) {
    v.health = SensorVerdict::Health::Invalid;
    v.reason = sensor + " message carries NaN";
    return v;
  }
  v.health = SensorVerdict::Health::Fresh;
  return v;
}

}  // namespace locomod::deploy
