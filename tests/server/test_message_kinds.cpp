#include <catch2/catch.hpp>

#include "server/deploy/message_kinds.h"

using namespace locomod;
using namespace locomod::deploy;

TEST_CASE("the targets' and the attitude's messages come from the robot file, then the command line",
          "[message_kinds]") {
  DeployConfig robot;
  robot.path = "robots/x.json";
  MessageKinds k = message_kinds(robot, "", "");
  CHECK(k.targets == TargetMessage::JointState);
  CHECK(k.attitude == AttitudeMessage::Imu);
  robot.output = "float64_array";
  robot.attitude = "odometry";
  k = message_kinds(robot, "", "");
  CHECK(k.targets == TargetMessage::Float64Array);
  CHECK(k.attitude == AttitudeMessage::Odometry);
  k = message_kinds(robot, "trajectory", "imu");
  CHECK(k.targets == TargetMessage::Trajectory);
  CHECK(std::string(attitude_name(k.attitude)) == "imu");
  CHECK_THROWS_WITH(message_kinds(robot, "position", ""),
                    "--output 'position': expected joint_state, float64_array or trajectory");
  robot.attitude = "gps";
  CHECK_THROWS_WITH(message_kinds(robot, "", ""), "robots/x.json: deploy.attitude 'gps': expected imu or odometry");
}
