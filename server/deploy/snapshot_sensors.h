// The behaviour sensors ("imu", "range": behaviour_sensors()) as a snapshot carries them: how
// often each was heard and whether its newest message may be used.
#pragma once

#include <cstdint>
#include <string>

#include "server/deploy/sensor_snapshot.h"
#include "server/deploy/sensor_watchdog.h"

namespace locomod::deploy {

/// How many messages of `sensor` ("imu" or "range") the snapshot has seen.
uint64_t messages_heard(const std::string& sensor, const SensorSnapshot& s);

/// `sensor` of the snapshot judged by `w` at `now_s`: fresh, silent, or carrying NaN (an IMU
/// orientation that is not a rotation, a NaN range); `label` names it in the reason.
SensorVerdict judge_sensor(const SensorWatchdog& w, const std::string& sensor, const std::string& label,
                           const SensorSnapshot& s, double now_s);

}  // namespace locomod::deploy
