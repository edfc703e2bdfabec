#include <catch2/catch.hpp>

#if LOCOMOD_TEST_WITH_ROS
#include "server/ros_bridge/joint_names.h"

using namespace locomod;

TEST_CASE("a JointState is put into controller order by its joints' names", "[joint_names]") {
  const std::vector<std::string> names = ros_bridge::joint_names(sim::robot_model("morf"));
  REQUIRE(names.size() == 18);
  CHECK(names.front() == "BC0");
  CHECK(names.back() == "FT5");
  const ros_bridge::JointOrder order({"a", "b", "c"});
  CHECK(*order.reorder({"c", "x", "a", "b"}, {3, 9, 1, 2}) == std::vector<double>{1, 2, 3});  // extras ignored
  CHECK_FALSE(order.reorder({"a", "b"}, {1, 2}));                                              // c missing
  CHECK_FALSE(order.reorder({"a", "b", "c"}, {1, 2}));                                         // a position missing
}
#endif
