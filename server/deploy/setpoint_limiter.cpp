#include "server/deploy/setpoint_limiter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace locomod::deploy {

SetpointLimiter::SetpointLimiter(std::vector<std::array<double, 2>> clamps, double max_step)
    : clamps_(std::move(clamps)), max_step_(max_step) {
  if (!(max_step_ > 0)) throw std::invalid_argument("set-point limiter: the step limit must be positive");
}

void SetpointLimiter::start(const std::vector<double>& q) {
  if (q.size() != clamps_.size())
    throw std::invalid_argument("set-point limiter: " + std::to_string(q.size()) + " joints given, the robot has " +
                                std::to_string(clamps_.size()));
  last_.resize(q.size());
  for (size_t j = 0; j < q.size(); ++j)
    last_[j] = std::clamp(std::isfinite(q[j]) ? q[j] : 0.5 * (clamps_[j][0] + clamps_[j][1]), clamps_[j][0], clamps_[j][1]);
}

const std::vector<double>& SetpointLimiter::limit(const std::vector<double>& wanted) {
  if (!started()) {
    start(wanted);
    return last_;
  }
  if (wanted.size() != last_.size())
    throw std::invalid_argument("set-point limiter: " + std::to_string(wanted.size()) + " targets for " +
                                std::to_string(last_.size()) + " joints");
  for (size_t j = 0; j < wanted.size(); ++j) {
    if (!std::isfinite(wanted[j])) continue;
    const double clamped = std::clamp(wanted[j], clamps_[j][0], clamps_[j][1]);
    // Within reach the target itself, bit for bit: what the controller computed is what is sent.
    last_[j] = std::abs(clamped - last_[j]) <= max_step_ ? clamped : last_[j] + std::copysign(max_step_, clamped - last_[j]);
  }
  return last_;
}

bool SetpointLimiter::reached(const std::vector<double>& wanted) const {
  if (wanted.size() != last_.size()) return false;
  for (size_t j = 0; j < wanted.size(); ++j)
    if (std::abs(std::clamp(wanted[j], clamps_[j][0], clamps_[j][1]) - last_[j]) > 1e-9) return false;
  return true;
}

}  // namespace locomod::deploy
