#include "core/gait_module.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace locomod {

namespace {

/// offset's value for each joint of the base, in the base's order; throws for a name it lacks.
std::vector<double> offsets_by_joint(const WeightSet& base, size_t joints, const std::map<std::string, double>& offset) {
  std::vector<double> by_joint(joints, 0.0);
  for (const auto& [name, value] : offset) {
    const auto it = std::find(base.joint_groups.begin(), base.joint_groups.end(), name);
    if (it == base.joint_groups.end()) {
      std::string known;
      for (const std::string& g : base.joint_groups) known += (known.empty() ? "" : ", ") + g;
      throw std::invalid_argument("offset: '" + name + "' is not a joint group of the base (" +
                                  (known.empty() ? "it names none" : known) + ")");
    }
    if (!std::isfinite(value)) throw std::invalid_argument("offset: '" + name + "' expected a finite number");
    by_joint[static_cast<size_t>(it - base.joint_groups.begin())] = value;
  }
  return by_joint;
}

size_t whole_joints(const WeightSet& base) {
  const size_t kernels = static_cast<size_t>(base.kernels);
  if (kernels == 0 || base.weights.empty() || base.weights.size() % kernels != 0)
    throw std::invalid_argument("base: expected whole joints of " + std::to_string(kernels) + " weights, found " +
                                std::to_string(base.weights.size()));
  return base.weights.size() / kernels;
}

std::string offset_text(const std::map<std::string, double>& offset) {
  std::string text;
  for (const auto& [name, value] : offset) text += ", offset " + name + " " + std::to_string(value);
  return text;
}

}  // namespace

WeightSet damped_gait_module(const WeightSet& base, double damping, const std::string& behaviour,
                             const std::map<std::string, double>& offset) {
  if (!(damping >= 0 && damping <= 1)) throw std::invalid_argument("damping: expected a number in [0, 1]");
  const size_t kernels = static_cast<size_t>(base.kernels);
  const std::vector<double> joint_offset = offsets_by_joint(base, whole_joints(base), offset);
  WeightSet module = base;
  module.behaviour = behaviour;
  module.params.clear();
  module.learned_on.clear();
  module.provenance = {};
  module.provenance.job = "damped gait of '" + base.provenance.job + "' by " + std::to_string(damping) + offset_text(offset);
  module.provenance.locomod_version = base.provenance.locomod_version;
  for (size_t first = 0; first < base.weights.size(); first += kernels) {
    // Summed in order from zero, so that the numbers match scripts that made earlier starts.
    double sum = 0;
    for (size_t i = first; i < first + kernels; ++i) sum += base.weights[i];
    const double mean = sum / static_cast<double>(kernels);
    // Only named joints get the addition: the others keep their bytes (no 0.0 for a -0.0).
    const bool moved = joint_offset[first / kernels] != 0.0;
    for (size_t i = first; i < first + kernels; ++i) {
      module.weights[i] = damping * (mean - base.weights[i]);
      if (moved) module.weights[i] += joint_offset[first / kernels];
    }
  }
  return module;
}

WeightSet shifted_gait(const WeightSet& base, const std::map<std::string, double>& offset) {
  if (base.behaviour != "base")
    throw std::invalid_argument("base: expected a base weight set, found one for '" + base.behaviour + "'");
  if (offset.empty()) throw std::invalid_argument("offset: expected at least one joint group to move");
  const size_t kernels = static_cast<size_t>(base.kernels);
  const std::vector<double> joint_offset = offsets_by_joint(base, whole_joints(base), offset);
  WeightSet shifted = base;
  shifted.provenance = {};
  shifted.provenance.job = "shifted gait of '" + base.provenance.job + "'" + offset_text(offset);
  shifted.provenance.locomod_version = base.provenance.locomod_version;
  for (size_t i = 0; i < base.weights.size(); ++i)
    if (joint_offset[i / kernels] != 0.0) shifted.weights[i] += joint_offset[i / kernels];
  return shifted;
}

}  // namespace locomod
