// Robot layouts for core tests, built in code so that core tests need no robot file.
#pragma once

#include <string>
#include <vector>

#include "core/robot_layout.h"
#include "core/types.h"
#include "core/weight_set.h"

namespace locomod::test {

/// Legs named by `positions` ("front", ...), sides alternating left/right when `alternate`,
/// else the first half left; phases as given; three joint groups BC, CF, FT.
inline RobotLayout layout(const std::string& robot, const std::vector<double>& phases,
                          const std::vector<int>& sides, const std::vector<LocomodLegPosition>& positions) {
  RobotLayout l;
  l.robot = robot;
  l.joint_groups = {"BC", "CF", "FT"};
  l.stance = {0, 0.35, -0.04};
  for (size_t i = 0; i < phases.size(); ++i)
    l.legs.push_back({robot + "_leg" + std::to_string(i), {sides[i], positions[i], 0.0, phases[i]}});
  l.walk_height_m = 0.07;
  l.width_m = 0.37;
  l.height_m = 0.16;
  l.leg_length_m = 0.25;
  return l;
}

/// MORF's body plan: legs front, middle, hind left then right, in a tripod.
inline RobotLayout hexapod() {
  return layout("hexapod", {0, 0.5, 0, 0.5, 0, 0.5}, {1, 1, 1, -1, -1, -1},
                {LOCOMOD_LEG_FRONT, LOCOMOD_LEG_MIDDLE, LOCOMOD_LEG_HIND, LOCOMOD_LEG_FRONT, LOCOMOD_LEG_MIDDLE,
                 LOCOMOD_LEG_HIND});
}

/// A trotting quadruped: front left, front right, hind left, hind right.
inline RobotLayout quadruped() {
  return layout("quadruped", {0, 0.5, 0.5, 0}, {1, -1, 1, -1},
                {LOCOMOD_LEG_FRONT, LOCOMOD_LEG_FRONT, LOCOMOD_LEG_HIND, LOCOMOD_LEG_HIND});
}

/// A weight set of `behaviour` that fits `l`, all weights `value`.
inline WeightSet weights_for(const RobotLayout& l, const std::string& behaviour, double value = 0.0) {
  WeightSet w;
  w.behaviour = behaviour;
  w.robot = l.robot;
  w.joint_groups = l.joint_groups;
  w.weights.assign(l.weights_per_set(), value);
  return w;
}

}  // namespace locomod::test
