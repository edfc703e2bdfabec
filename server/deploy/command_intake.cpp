#include "server/deploy/command_intake.h"

#include <cmath>
#include <optional>

namespace locomod::deploy {

void CommandIntake::post(const std::string& command) {
  std::lock_guard<std::mutex> lock(posted_mutex_);
  posted_.push_back(command);
}

const std::vector<std::string>& CommandIntake::gather(RobotLink& link, const SensorSnapshot& s,
                                                      HeadingArbiter& heading) {
  commands_.clear();
  if (std::unique_lock<std::mutex> lock(posted_mutex_, std::try_to_lock); lock.owns_lock()) commands_.swap(posted_);
  for (std::string& c : link.take_commands()) commands_.push_back(std::move(c));
  if (s.joy.count != joy_count_) {
    joy_count_ = s.joy.count;
    for (const std::string& c : joystick_.pressed(s.joy.value)) commands_.push_back(c);
    heading.joystick(joystick_.steering(s.joy.value));
  }
  if (s.heading.count != heading_count_) {
    heading_count_ = s.heading.count;
    heading.topic(std::isfinite(s.heading.value) ? std::optional<double>(s.heading.value) : std::nullopt);
  }
  return commands_;
}

}  // namespace locomod::deploy
