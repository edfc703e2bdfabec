#include "core/normal_sampler.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace locomod {

double NormalSampler::operator()() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // 53-bit uniforms; u1 in (0, 1] keeps log() finite.
  const double u1 = static_cast<double>((rng_() >> 11) + 1) * 0x1p-53;
  const double u2 = static_cast<double>(rng_() >> 11) * 0x1p-53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * M_PI * u2);
  has_spare_ = true;
  return r * std::cos(2.0 * M_PI * u2);
}

nlohmann::json NormalSampler::state() const {
  std::ostringstream engine;
  engine << rng_;
  return {{"mt19937_64", engine.str()}, {"has_spare", has_spare_}, {"spare", spare_}};
}

NormalSampler NormalSampler::from_state(const nlohmann::json& j) {
  NormalSampler s(0);
  try {
    std::istringstream engine(j.at("mt19937_64").get<std::string>());
    engine >> s.rng_;
    if (!engine) throw std::runtime_error("unreadable mt19937_64 state");
    s.has_spare_ = j.at("has_spare").get<bool>();
    s.spare_ = j.at("spare").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("normal sampler state: ") + e.what());
  }
  return s;
}

}  // namespace locomod
