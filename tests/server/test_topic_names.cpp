#include <catch2/catch.hpp>

#include "server/deploy/topic_names.h"

using namespace locomod;

TEST_CASE("topic names come from the defaults, the robot file, then the command line", "[topic_names]") {
  deploy::DeployConfig robot;
  robot.topics["imu"] = "/morf/imu";
  robot.topics["range"] = "/morf/range";
  const deploy::TopicNames t = deploy::topic_names(robot, {"range=/head/range"});
  CHECK(t.at("imu") == "/morf/imu");
  CHECK(t.at("range") == "/head/range");
  CHECK(t.at("joint_targets") == "joint_targets");
  CHECK(t.size() == deploy::deploy_topic_roles().size());
  CHECK_THROWS_WITH(deploy::topic_names(robot, {"lidar=/x"}), Catch::Contains("unknown role 'lidar'"));
  CHECK_THROWS_WITH(deploy::topic_names(robot, {"imu"}), Catch::Contains("expected ROLE=NAME"));
}
