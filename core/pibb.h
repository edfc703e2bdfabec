// PI^BB: black-box policy improvement with path integrals (paper, Algorithm S1).
#pragma once

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/normal_sampler.h"

namespace locomod {

/// PI^BB settings; the defaults are the paper's (K = 8, gamma = 0.995, h = 10).
struct PibbConfig {
  int rollouts = 8;     // K
  double sigma = 0.02;  // initial exploration noise
  double decay = 0.995; // gamma, sigma *= gamma per iteration
  double h = 10.0;      // eliteness
  uint64_t seed = 1;
  /// Per parameter, multiplies sigma (0 keeps that parameter where it starts); empty: 1 for all.
  std::vector<double> noise_scale;
};

/// PI^BB black-box policy improvement (paper Algorithm S1) with an ask/tell interface.
class Pibb {
 public:
  Pibb(std::vector<double> theta0, const PibbConfig& cfg);
  /// K perturbed parameter vectors (theta + eps_k); calling it again before tell() returns
  /// the same vectors.
  std::vector<std::vector<double>> ask();
  /// Updates theta from the K rewards of the last ask(), decays sigma, ++iteration.
  void tell(const std::vector<double>& rewards);
  const std::vector<double>& theta() const;
  double sigma() const;
  int iteration() const;
  /// Whole state (theta, sigma, iteration, generator state) so that a resumed run continues
  /// bit-identically.
  nlohmann::json state() const;
  static Pibb from_state(const nlohmann::json& j);

 private:
  PibbConfig cfg_;
  std::vector<double> theta_;
  double sigma_;
  int iteration_ = 0;
  NormalSampler normal_;
  std::vector<std::vector<double>> eps_;  // noise of the pending ask(); empty when none
};

}  // namespace locomod
