// Gaussian samples whose whole generator state can be saved and restored.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

namespace locomod {

/// Standard normal samples by Box-Muller on std::mt19937_64. Unlike std::normal_distribution
/// its cached second value is part of the state, so a restored sampler continues bit-identically.
class NormalSampler {
 public:
  explicit NormalSampler(uint64_t seed) : rng_(seed) {}
  double operator()();
  nlohmann::json state() const;
  static NormalSampler from_state(const nlohmann::json& j);

 private:
  std::mt19937_64 rng_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace locomod
