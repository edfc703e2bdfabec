#include "core/controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace locomod {

namespace {
constexpr double kRbfVariance = 0.04;  // sigma_RBF^2 of the paper

void check_weights(const WeightSet& w, const std::string& what) {
  if (w.kernels != kKernels || w.encoding != "indirect")
    throw std::invalid_argument(what + ": only " + std::to_string(kKernels) +
                                "-kernel \"indirect\" weight sets are supported");
  for (double v : w.weights)
    if (!std::isfinite(v)) throw std::invalid_argument(what + ": weights must be finite");
}

// Per joint group g, sum_h P_h W[h + kKernels g].
using GroupDots = std::array<double, kJointGroups>;
GroupDots dots(const std::array<double, kKernels>& p, const std::array<double, kWeightsPerSet>& w) {
  GroupDots d{};
  for (int g = 0; g < kJointGroups; ++g)
    for (int h = 0; h < kKernels; ++h) d[g] += p[h] * w[h + kKernels * g];
  return d;
}
}  // namespace

Controller::Controller(const WeightSet& base, const CpgConfig& cfg) : osc_(cfg) {
  check_weights(base, "base weight set");
  base_ = base.weights;
  const CpgCycle cycle = measure_cycle(cfg);
  period_steps_ = static_cast<int>(std::lround(cycle.period));
  delay_ = static_cast<int>(std::lround(cycle.period / 2));
  for (int h = 0; h < kKernels; ++h) {
    const size_t at = static_cast<size_t>(std::lround(h * cycle.period / kKernels));
    centres_[h] = cycle.samples[std::min(at, cycle.samples.size() - 1)];
  }
  history_.resize(delay_ + 1);
  contributions_.push_back({"base", {}});
  reset(0);
}

Controller::Kernels Controller::kernels_at(const CpgOutput& o) const {
  Kernels p;
  for (int h = 0; h < kKernels; ++h) {
    const double d0 = o[0] - centres_[h][0], d1 = o[1] - centres_[h][1];
    p[h] = std::exp(-(d0 * d0 + d1 * d1) / kRbfVariance);
  }
  return p;
}

int Controller::index_of(const std::string& name) const {
  for (size_t i = 0; i < modules_.size(); ++i)
    if (contributions_[i + 1].name == name) return static_cast<int>(i);
  return -1;
}

Controller::Module& Controller::module(const std::string& name) {
  const int i = index_of(name);
  if (i < 0) throw std::invalid_argument("controller: no module named '" + name + "'");
  return modules_[i];
}

void Controller::add_module(const std::string& name, const LocomodPlugin* plugin,
                            const WeightSet& weights, std::vector<double> params) {
  if (name.empty() || name == "base" || index_of(name) >= 0)
    throw std::invalid_argument("controller: module name '" + name + "' is empty, reserved or taken");
  check_weights(weights, "module '" + name + "'");
  Module m;
  m.weights = weights.weights;
  if (plugin) {
    if (params.empty())
      for (uint32_t i = 0; i < plugin->param_count; ++i) params.push_back(plugin->params[i].value);
    if (params.size() != plugin->param_count)
      throw std::invalid_argument("module '" + name + "': " + std::to_string(params.size()) +
                                  " parameter values for plugin '" + plugin->name + "', which has " +
                                  std::to_string(plugin->param_count));
    m.filter.emplace(*plugin, std::move(params));
  } else if (!params.empty()) {
    throw std::invalid_argument("module '" + name + "': parameter values given without a plugin");
  }
  modules_.push_back(std::move(m));
  contributions_.push_back({name, {}});
  silenced_.push_back(0);
  relink_inhibitions();
}

void Controller::remove_module(const std::string& name) {
  const int i = index_of(name);
  if (i < 0) throw std::invalid_argument("controller: no module named '" + name + "'");
  modules_.erase(modules_.begin() + i);
  contributions_.erase(contributions_.begin() + i + 1);
  silenced_.pop_back();
  relink_inhibitions();
}

void Controller::relink_inhibitions() {
  for (Module& m : modules_) {
    m.inhibits.clear();
    if (!m.filter || !m.filter->plugin().inhibits) continue;
    std::stringstream list(m.filter->plugin().inhibits);
    std::string item;
    while (std::getline(list, item, ',')) {
      const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
      if (b == std::string::npos) continue;
      // Modules that are not loaded are simply not there to silence.
      const int k = index_of(item.substr(b, e - b + 1));
      if (k >= 0) m.inhibits.push_back(k);
    }
  }
}

void Controller::set_enabled(const std::string& name, bool enabled) { module(name).enabled = enabled; }
void Controller::set_activation(const std::string& name, double activation) { module(name).activation = activation; }
void Controller::set_signals(const std::string& name, const LegSignals& s) { module(name).signals = s; }
bool Controller::has_module(const std::string& name) const { return index_of(name) >= 0; }

void Controller::reset(int warmup_steps) {
  o_ = kCpgInitial;
  // Until the delay line has filled, legs 1, 3, 5 hold the kernels of the initial state.
  const Kernels initial = kernels_at(o_);
  for (Kernels& k : history_) k = initial;
  head_ = 0;
  for (int t = 0; t < warmup_steps; ++t) {
    o_ = osc_.next(o_);
    head_ = (head_ + 1) % static_cast<int>(history_.size());
    history_[head_] = kernels_at(o_);
  }
  for (Module& m : modules_) {
    if (!m.filter) continue;  // plugin-less signals belong to the caller
    m.signals = {};
    m.filter->reset();
  }
  for (Contribution& c : contributions_) c.value = {};
  targets_ = {};
}

const JointTargets& Controller::step(const SensorFrame& frame) {
  o_ = osc_.next(o_);
  const int size = static_cast<int>(history_.size());
  head_ = (head_ + 1) % size;
  history_[head_] = kernels_at(o_);
  const Kernels& now = history_[head_];
  const Kernels& late = history_[(head_ + 1) % size];  // delay_ steps old

  const size_t n = modules_.size();
  for (size_t i = 0; i < n; ++i) {
    Module& m = modules_[i];
    if (m.filter) m.signals = m.filter->step(frame, m.activation);
    silenced_[i] = !m.enabled;
  }
  for (const Module& m : modules_)
    if (m.enabled && m.activation > 0.5)
      for (int k : m.inhibits) silenced_[k] = 1;

  const GroupDots base_now = dots(now, base_), base_late = dots(late, base_);
  JointTargets& base = contributions_[0].value;
  for (int leg = 0; leg < kLegs; ++leg)
    for (int g = 0; g < kJointGroups; ++g)
      base[leg * kJointGroups + g] = (leg % 2 ? base_late : base_now)[g];
  targets_ = base;

  for (size_t i = 0; i < n; ++i) {
    JointTargets& c = contributions_[i + 1].value;
    if (silenced_[i]) {
      c = {};
      continue;
    }
    const Module& m = modules_[i];
    const GroupDots d_now = dots(now, m.weights), d_late = dots(late, m.weights);
    for (int leg = 0; leg < kLegs; ++leg)
      for (int g = 0; g < kJointGroups; ++g) {
        const int j = leg * kJointGroups + g;
        c[j] = m.signals[leg] * (leg % 2 ? d_late : d_now)[g];
        targets_[j] += c[j];
      }
  }
  return targets_;
}

const std::vector<Controller::Contribution>& Controller::contributions() const { return contributions_; }
int Controller::period_steps() const { return period_steps_; }
int Controller::delay_steps() const { return delay_; }
const std::array<CpgOutput, kKernels>& Controller::centres() const { return centres_; }
const CpgOutput& Controller::cpg_output() const { return o_; }
const std::array<double, kKernels>& Controller::kernels() const { return history_[head_]; }

}  // namespace locomod
