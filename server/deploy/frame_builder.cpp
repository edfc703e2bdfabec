#include "server/deploy/frame_builder.h"

#include <cmath>

namespace locomod::deploy {

SensorFrame FrameBuilder::frame(const SensorSnapshot& s, double t_s, const HeadingArbiter& heading, bool range_fresh) {
  SensorFrame f{};
  f.time_s = t_s;
  f.leg_count = static_cast<uint32_t>(robot_.leg_count());
  const Attitude a = attitude_of(s.imu.value.orientation.normalized().toRotationMatrix());
  f.roll = a.roll;
  f.pitch = a.pitch;
  f.yaw = unwrap_(a.yaw);
  last_yaw_ = a.yaw;
  const std::optional<double> target = heading.target(a.yaw);
  heading_error_.reset();
  if (target) {
    f.has_target = 1;
    f.heading_error = *(heading_error_ = locomod::heading_error(a.yaw, *target));
  }
  const double cutoff = robot_.optic_cutoff;
  f.optic_hit = range_fresh && std::isfinite(s.range.value) && s.range.value < cutoff ? 1 : 0;
  f.optic_distance = f.optic_hit ? s.range.value : cutoff;
  return f;
}

}  // namespace locomod::deploy
