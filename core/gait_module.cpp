#include "core/gait_module.h"

#include <stdexcept>

namespace locomod {

WeightSet damped_gait_module(const WeightSet& base, double damping, const std::string& behaviour) {
  if (!(damping >= 0 && damping <= 1)) throw std::invalid_argument("damping: expected a number in [0, 1]");
  const size_t kernels = static_cast<size_t>(base.kernels);
  if (kernels == 0 || base.weights.empty() || base.weights.size() % kernels != 0)
    throw std::invalid_argument("base: expected whole joints of " + std::to_string(kernels) + " weights, found " +
                                std::to_string(base.weights.size()));
  WeightSet module = base;
  module.behaviour = behaviour;
  module.params.clear();
  module.learned_on.clear();
  module.provenance = {};
  module.provenance.job = "damped gait of '" + base.provenance.job + "' by " + std::to_string(damping);
  module.provenance.locomod_version = base.provenance.locomod_version;
  for (size_t first = 0; first < base.weights.size(); first += kernels) {
    // Summed in order from zero, so that the numbers match scripts that made earlier starts.
    double sum = 0;
    for (size_t i = first; i < first + kernels; ++i) sum += base.weights[i];
    const double mean = sum / static_cast<double>(kernels);
    for (size_t i = first; i < first + kernels; ++i) module.weights[i] = damping * (mean - base.weights[i]);
  }
  return module;
}

}  // namespace locomod
