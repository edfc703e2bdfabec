// Shared helpers of the sim tests: the published base weights, a flat scene, a controller.
#pragma once

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/controller.h"
#include "core/home.h"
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

inline std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// A copy of robots/morf.{json,urdf} with one edit in `file` ("json" or "urdf").
inline std::string edited_robot(const std::string& tag, const std::string& file, const std::string& from,
                                const std::string& to) {
  const std::string home = locomod_home() + "/robots/morf.";
  const std::string dir = std::string(LOCOMOD_TEST_BINARY_DIR) + "/";
  for (const std::string ext : {"json", "urdf"}) {
    std::string text = text_of(home + ext);
    if (ext == file) {
      const size_t at = text.find(from);
      REQUIRE(at != std::string::npos);
      text.replace(at, from.size(), to);
    }
    if (ext == "json") text.replace(text.find("\"morf.urdf\""), 11, "\"" + tag + ".urdf\"");
    std::ofstream(dir + tag + "." + ext) << text;
  }
  return dir + tag + ".json";
}

}  // namespace locomod::sim::test
