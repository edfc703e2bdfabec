// One set of plastic weights of the motor network and where it came from.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/types.h"

namespace locomod {

/// Where a weight set came from: the training job, its iteration and reward, the seed.
struct Provenance {
  std::string job;
  int iteration = -1;
  double reward = 0;
  uint64_t seed = 0;
  std::string locomod_version;
};

/// The plastic weights of one behaviour, shared by all legs ("indirect" encoding): kKernels
/// weights per joint of a leg, joint group after joint group (MORF: [0,20) BC, [20,40) CF,
/// [40,60) FT, the paper's 60).
struct WeightSet {
  std::string behaviour;  // "base", "obstacle", ...
  std::string robot;      // the robot it was learned on
  /// Names of a leg's joints in the robot it was made for; empty in files made before they
  /// were recorded, whose joint count is then weights.size() / kernels.
  std::vector<std::string> joint_groups;
  int kernels = kKernels;
  std::string encoding = "indirect";
  std::vector<double> weights;
  /// Plugin parameters the set was learned with where they differ from the plugin's defaults
  /// (the training job's "params"). A module's filter must run with them when it is deployed.
  std::map<std::string, double> params;
  /// Modules: weight_fingerprint() of the base they were learned on, so that a job can refuse
  /// to stack them on another base. Empty for a base and for sets made before it was recorded.
  std::string learned_on;
  Provenance provenance;
};

}  // namespace locomod
