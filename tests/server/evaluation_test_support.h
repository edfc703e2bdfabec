// Helpers of the evaluation tests: weight files of a small walking controller and plan files,
// written into a temporary folder.
#pragma once

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/weight_set_io.h"
#include "server_test_support.h"

namespace locomod::test {

/// A tripod-like gait for MORF made up for tests (not the published weights, which tests may not have).
inline WeightSet walking_weights() {
  WeightSet w;
  w.behaviour = "base";
  w.robot = "morf";
  w.joint_groups = {"BC", "CF", "FT"};
  w.weights.resize(3 * kKernels);
  for (int i = 0; i < kKernels; ++i) {
    const double phase = 2 * M_PI * i / kKernels;
    w.weights[i] = 0.3 * std::sin(phase);
    w.weights[kKernels + i] = 1.8 + 0.3 * std::cos(phase);
    w.weights[2 * kKernels + i] = -0.4;
  }
  return w;
}

/// A module weight set of `behaviour` with small non-zero weights.
inline WeightSet module_weights(const std::string& behaviour) {
  WeightSet w;
  w.behaviour = behaviour;
  w.robot = "morf";
  w.joint_groups = {"BC", "CF", "FT"};
  for (int i = 0; i < 3 * kKernels; ++i) w.weights.push_back(0.05 * ((i % 3) - 1));
  return w;
}

/// `dir` gets base.json, obstacle.json and posture.json weight files.
inline void write_weight_files(const std::string& dir) {
  write_weight_set(dir + "/base.json", walking_weights());
  write_weight_set(dir + "/obstacle.json", module_weights("obstacle"));
  write_weight_set(dir + "/posture.json", module_weights("posture"));
}

inline std::string write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream(path) << j.dump(2);
  return path;
}

/// Two scenes, each swept over two plate heights, three seeds, 1 s rollouts: 12 rollouts.
inline nlohmann::json twelve_rollout_plan() {
  return {{"format", "locomod.eval"},
          {"version", 1},
          {"name", "twelve"},
          {"controller", "base.json"},
          {"modules", {"obstacle.json"}},
          {"cases",
           {{{"name", "obstacle"},
             {"scene", "obstacle"},
             {"seconds", 1},
             {"seeds", {{"from", 101}, {"count", 3}}},
             {"set", {{"plate_height", {0.04, 0.06}}}}},
            {{"name", "posture"},
             {"scene", "posture"},
             {"seconds", 1},
             {"seeds", {101, 102, 103}},
             {"set", {{"plate_height", {0.02, 0.05}}}},
             {"without", {"obstacle"}}}}}};
}

/// A plan the job server accepts (the tree's weights, scenes by name): base + obstacle against
/// base on a plate swept over two heights and a sensor fault, 1 s rollouts: 12 rollouts.
inline nlohmann::json tree_plan() {
  return {{"format", "locomod.eval"},
          {"version", 1},
          {"name", "tree"},
          {"label", "base + obstacle"},
          {"controller", "weights/morf/base.json"},
          {"modules", {"weights/morf/obstacle.json"}},
          {"baseline", {{"controller", "weights/morf/base.json"}, {"label", "base"}}},
          {"cases",
           {{{"name", "plates"},
             {"scene", "obstacle"},
             {"seconds", 1},
             {"seeds", {{"from", 101}, {"count", 2}}},
             {"set", {{"plate_height", {0.03, 0.06}}}}},
            {{"name", "fault"}, {"scene", "obstacle"}, {"seconds", 1}, {"seeds", {101, 102}},
             {"remove_at", {{"obstacle", 0.5}}}, {"record", {101}}}}}};
}

}  // namespace locomod::test
