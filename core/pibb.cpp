#include "core/pibb.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace locomod {

namespace {
constexpr const char* kStateFormat = "locomod.pibb";
constexpr int kStateVersion = 1;

void check_config(const PibbConfig& c) {
  if (c.rollouts < 1 || !(c.sigma >= 0) || !(c.decay > 0) || !std::isfinite(c.h))
    throw std::invalid_argument("PI^BB config: needs rollouts >= 1, sigma >= 0, decay > 0, finite h");
}
}  // namespace

Pibb::Pibb(std::vector<double> theta0, const PibbConfig& cfg)
    : cfg_(cfg), theta_(std::move(theta0)), sigma_(cfg.sigma), normal_(cfg.seed) {
  check_config(cfg_);
  if (theta_.empty()) throw std::invalid_argument("PI^BB: empty parameter vector");
  if (!cfg_.noise_scale.empty() && cfg_.noise_scale.size() != theta_.size())
    throw std::invalid_argument("PI^BB: " + std::to_string(cfg_.noise_scale.size()) + " noise scales for " +
                                std::to_string(theta_.size()) + " parameters");
}

std::vector<std::vector<double>> Pibb::ask() {
  if (eps_.empty()) {
    eps_.assign(cfg_.rollouts, std::vector<double>(theta_.size()));
    // Every parameter draws its normal even when scaled to 0, so the stream does not depend on the scales.
    for (auto& e : eps_)
      for (size_t i = 0; i < e.size(); ++i)
        e[i] = sigma_ * normal_() * (cfg_.noise_scale.empty() ? 1.0 : cfg_.noise_scale[i]);
  }
  std::vector<std::vector<double>> out = eps_;
  for (auto& v : out)
    for (size_t i = 0; i < v.size(); ++i) v[i] += theta_[i];
  return out;
}

void Pibb::tell(const std::vector<double>& rewards) {
  if (eps_.empty()) throw std::logic_error("PI^BB: tell() without a pending ask()");
  if (rewards.size() != eps_.size())
    throw std::invalid_argument("PI^BB: " + std::to_string(rewards.size()) + " rewards for " +
                                std::to_string(eps_.size()) + " roll-outs");
  for (double r : rewards)
    if (!std::isfinite(r)) throw std::invalid_argument("PI^BB: reward is not finite");
  const auto [lo, hi] = std::minmax_element(rewards.begin(), rewards.end());
  const double range = *hi - *lo;
  std::vector<double> p(rewards.size());
  double sum = 0;
  for (size_t k = 0; k < p.size(); ++k) {
    // Equal rewards: every S_k = e^0, a plain average of the noise.
    p[k] = std::exp(range > 0 ? cfg_.h * (rewards[k] - *lo) / range : 0.0);
    sum += p[k];
  }
  for (double& x : p) x /= sum;
  for (size_t i = 0; i < theta_.size(); ++i) {
    double delta = 0;
    for (size_t k = 0; k < p.size(); ++k) delta += p[k] * eps_[k][i];
    theta_[i] += delta;
  }
  sigma_ *= cfg_.decay;
  ++iteration_;
  eps_.clear();
}

const std::vector<double>& Pibb::theta() const { return theta_; }
double Pibb::sigma() const { return sigma_; }
int Pibb::iteration() const { return iteration_; }

nlohmann::json Pibb::state() const {
  return {{"format", kStateFormat},
          {"version", kStateVersion},
          {"config",
           {{"rollouts", cfg_.rollouts}, {"sigma", cfg_.sigma}, {"decay", cfg_.decay}, {"h", cfg_.h},
            {"seed", cfg_.seed}, {"noise_scale", cfg_.noise_scale}}},
          {"theta", theta_},
          {"sigma", sigma_},
          {"iteration", iteration_},
          {"normal", normal_.state()},
          {"pending_eps", eps_}};
}

Pibb Pibb::from_state(const nlohmann::json& j) {
  try {
    if (j.at("format") != kStateFormat || j.at("version") != kStateVersion)
      throw std::runtime_error("not a version-1 locomod.pibb state");
    const nlohmann::json& c = j.at("config");
    PibbConfig cfg;
    cfg.rollouts = c.at("rollouts").get<int>();
    cfg.sigma = c.at("sigma").get<double>();
    cfg.decay = c.at("decay").get<double>();
    cfg.h = c.at("h").get<double>();
    cfg.seed = c.at("seed").get<uint64_t>();
    if (c.contains("noise_scale")) cfg.noise_scale = c.at("noise_scale").get<std::vector<double>>();  // newer states
    Pibb p(j.at("theta").get<std::vector<double>>(), cfg);
    p.sigma_ = j.at("sigma").get<double>();
    p.iteration_ = j.at("iteration").get<int>();
    p.normal_ = NormalSampler::from_state(j.at("normal"));
    p.eps_ = j.at("pending_eps").get<std::vector<std::vector<double>>>();
    if (!p.eps_.empty() && p.eps_.size() != static_cast<size_t>(cfg.rollouts))
      throw std::runtime_error("pending_eps has the wrong number of roll-outs");
    for (const auto& e : p.eps_)
      if (e.size() != p.theta_.size()) throw std::runtime_error("pending_eps has the wrong dimension");
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("PI^BB state: ") + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("PI^BB state: ") + e.what());
  }
}

}  // namespace locomod
