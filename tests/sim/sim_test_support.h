// Shared helpers of the sim tests: the published base weights, a flat scene, a controller.
#pragma once

#include <filesystem>
#include <string>

#include "core/controller.h"
#include "core/weight_set_io.h"
#include "sim/scene.h"

namespace locomod::sim::test {

inline std::string reference_dir() { return std::string(LOCOMOD_TEST_SHARED_DIR) + "/reference"; }
inline bool have_reference() { return std::filesystem::is_directory(reference_dir()); }
inline WeightSet published_base() { return read_weight_set(reference_dir() + "/weights/RL_job_base.json"); }

/// A constant stance: every kernel of a joint group gets the group's mean weight (radians).
inline WeightSet constant_stance(const WeightSet& from) {
  WeightSet w = from;
  for (int g = 0; g < kJointGroups; ++g) {
    double mean = 0;
    for (int i = 0; i < kKernels; ++i) mean += from.weights[g * kKernels + i] / kKernels;
    for (int i = 0; i < kKernels; ++i) w.weights[g * kKernels + i] = mean;
  }
  return w;
}

inline Scene flat_scene() {
  Scene s;
  s.name = "flat";
  return s;
}

}  // namespace locomod::sim::test
