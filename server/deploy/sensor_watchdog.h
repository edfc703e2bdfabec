// Whether a sensor can be trusted this control step: it has spoken recently enough, and what it
// said is a number.
#pragma once

#include <cstdint>
#include <string>

namespace locomod::deploy {

/// One sensor's state at a control step.
struct SensorVerdict {
  enum class Health { Fresh, Silent, Invalid };
  Health health = Health::Silent;
  std::string reason;  // empty when fresh: "imu silent for 0.034 s", "imu message carries NaN"
  bool fresh() const { return health == Health::Fresh; }
};

/// Judges sensors against one silence limit. A sensor never heard from is silent.
class SensorWatchdog {
 public:
  explicit SensorWatchdog(double timeout_s) : timeout_s_(timeout_s) {}
  /// count and received_s as in Latest<T>; `valid` says whether its newest message is usable.
  SensorVerdict judge(const std::string& sensor, uint64_t count, double received_s, bool valid, double now_s) const;
  double timeout_s() const { return timeout_s_; }

 private:
  double timeout_s_;
};

}  // namespace locomod::deploy
