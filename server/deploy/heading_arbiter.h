// Which heading target the controller steers to when several sources give one: the heading
// topic (a planner, sim-robot's operator), an operator's command, the joystick.
#pragma once

#include <optional>

namespace locomod::deploy {

/// The one heading rule (docs/deploy.md, "Heading"): the heading topic is followed until an
/// operator speaks (a `heading`, `turn` or `heading off` command, or the joystick deflected);
/// from then on the operator's heading holds, and topic messages are kept but not followed,
/// until `heading follow`. While the joystick is deflected its heading wins over both.
class HeadingArbiter {
 public:
  enum class Source { Topic, Operator, Joystick };
  /// A heading topic message: a world yaw, rad; empty clears the topic's target.
  void topic(std::optional<double> yaw);
  /// `heading DEG` (world yaw, rad), `turn DEG` (rad left of `yaw_now`), `heading off`, `heading follow`.
  void heading(double yaw);
  void turn(double by, double yaw_now);
  void off();
  void follow();
  /// A joystick message: the steering offset from where the robot faces, rad; empty = centred.
  void joystick(std::optional<double> offset);
  /// The target world yaw for a robot facing `yaw_now`, empty for none.
  std::optional<double> target(double yaw_now) const;
  Source source() const;

 private:
  std::optional<double> topic_, operator_, steer_;
  bool follow_ = true;
};

/// "topic", "operator", "joystick".
const char* source_name(HeadingArbiter::Source s);

}  // namespace locomod::deploy
