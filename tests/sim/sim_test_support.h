// Shared helpers of the sim tests: the published base weights, a flat scene, a controller.
#pragma once

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/controller.h"
#include "core/home.h"
#include "core/weight_set_io.h"
#include "sim/robot_model.h"
#include "sim/scene.h"
#include "sim/scene_loader.h"

namespace locomod::sim::test {

inline std::string reference_dir() { return std::string(LOCOMOD_TEST_SHARED_DIR) + "/reference"; }
inline bool have_reference() { return std::filesystem::is_directory(reference_dir()); }
inline WeightSet published_base() { return read_weight_set(reference_dir() + "/weights/RL_job_base.json"); }

/// A constant stance: every kernel of a joint group gets the group's mean weight (radians).
inline WeightSet constant_stance(const WeightSet& from) {
  WeightSet w = from;
  for (int g = 0; g < static_cast<int>(from.weights.size()) / kKernels; ++g) {
    double mean = 0;
    for (int i = 0; i < kKernels; ++i) mean += from.weights[g * kKernels + i] / kKernels;
    for (int i = 0; i < kKernels; ++i) w.weights[g * kKernels + i] = mean;
  }
  return w;
}

inline const RobotModel& morf() { return robot_model("morf"); }

/// A weight set of `behaviour` for `robot`, every weight `value`.
inline WeightSet flat_set(const RobotModel& robot, const std::string& behaviour = "base", double value = 0.0) {
  WeightSet w;
  w.behaviour = behaviour;
  w.robot = robot.config.name;
  w.joint_groups = robot.layout.joint_groups;
  w.weights.assign(robot.layout.weights_per_set(), value);
  return w;
}

/// A controller of all-zero base weights for `robot`: the joints hold still at controller zero.
inline Controller idle_controller(const RobotModel& robot = morf()) { return Controller(flat_set(robot), robot.layout); }

/// MORF's robot_ quantities, for loading scenes that use them.
inline const SceneRobot& morf_vars() {
  static const SceneRobot v = morf().scene_variables();
  return v;
}

inline Scene flat_scene() {
  Scene s;
  s.name = "flat";
  return s;
}

inline std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// One text replacement in a robot's "json" or "urdf" file.
struct RobotEdit {
  std::string file, from, to;
};

/// A copy of robots/<robot>.{json,urdf} with the edits applied (each `from` must occur), saved as
/// <tag>.json and <tag>.urdf in the test binary folder; returns the JSON's path.
inline std::string edited_robot(const std::string& tag, const std::vector<RobotEdit>& edits,
                                const std::string& robot = "morf") {
  const std::string home = locomod_home() + "/robots/" + robot + ".";
  const std::string dir = std::string(LOCOMOD_TEST_BINARY_DIR) + "/";
  for (const std::string ext : {"json", "urdf"}) {
    std::string text = text_of(home + ext);
    for (const RobotEdit& e : edits) {
      if (e.file != ext) continue;
      const size_t at = text.find(e.from);
      REQUIRE(at != std::string::npos);
      text.replace(at, e.from.size(), e.to);
    }
    const std::string urdf = "\"" + robot + ".urdf\"";
    if (ext == "json") text.replace(text.find(urdf), urdf.size(), "\"" + tag + ".urdf\"");
    std::ofstream(dir + tag + "." + ext) << text;
  }
  return dir + tag + ".json";
}

inline std::string edited_robot(const std::string& tag, const std::string& file, const std::string& from,
                                const std::string& to) {
  return edited_robot(tag, {{file, from, to}});
}

}  // namespace locomod::sim::test
