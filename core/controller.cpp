#include "core/controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/weight_set_io.h"

namespace locomod {

namespace {
constexpr double kRbfVariance = 0.04;  // sigma_RBF^2 of the paper

// RBF centres mu_h: one period of the orbit sampled uniformly in phase.
std::array<CpgOutput, kKernels> centres_of(const CpgCycle& cycle) {
  std::array<CpgOutput, kKernels> c{};
  for (int h = 0; h < kKernels; ++h) {
    const size_t at = static_cast<size_t>(std::lround(h * cycle.period / kKernels));
    c[h] = cycle.samples[std::min(at, cycle.samples.size() - 1)];
  }
  return c;
}

double kernel(const CpgOutput& o, const CpgOutput& centre) {
  const double d0 = o[0] - centre[0], d1 = o[1] - centre[1];
  return std::exp(-(d0 * d0 + d1 * d1) / kRbfVariance);
}
}  // namespace

double mean_kernel_sum(const CpgConfig& cfg) {
  const CpgCycle cycle = measure_cycle(cfg);
  const std::array<CpgOutput, kKernels> centres = centres_of(cycle);
  double sum = 0;
  for (const CpgOutput& o : cycle.samples)
    for (const CpgOutput& c : centres) sum += kernel(o, c);
  return sum / cycle.samples.size();
}

void Controller::check_weights(const WeightSet& w, const std::string& what) const {
  if (w.kernels != kKernels || w.encoding != "indirect")
    throw std::invalid_argument(what + ": only " + std::to_string(kKernels) +
                                "-kernel \"indirect\" weight sets are supported");
  const std::string misfit = layout_mismatch(w, layout_);
  if (!misfit.empty()) throw std::invalid_argument(what + ": " + misfit);
  for (double v : w.weights)
    if (!std::isfinite(v)) throw std::invalid_argument(what + ": weights must be finite");
}

Controller::Controller(const WeightSet& base, const RobotLayout& layout, const CpgConfig& cfg)
    : layout_(layout), osc_(cfg) {
  layout_.check();
  view_ = std::make_shared<const RobotView>(layout_);
  check_weights(base, "base weight set");
  base_ = base.weights;
  const CpgCycle cycle = measure_cycle(cfg);
  period_steps_ = static_cast<int>(std::lround(cycle.period));
  for (const LegLayout& leg : layout_.legs) {
    const int d = static_cast<int>(std::lround(leg.tags.phase * cycle.period));
    auto at = std::find(delays_.begin(), delays_.end(), d);
    if (at == delays_.end()) at = delays_.insert(delays_.end(), d);
    leg_delay_.push_back(d);
    leg_delay_at_.push_back(static_cast<int>(at - delays_.begin()));
  }
  centres_ = centres_of(cycle);
  history_.resize(*std::max_element(leg_delay_.begin(), leg_delay_.end()) + 1);
  dots_.resize(delays_.size() * layout_.joints_per_leg());
  targets_.resize(layout_.joint_count());
  contributions_.push_back({"base", JointTargets(layout_.joint_count())});
  reset(0);
}

Controller::Kernels Controller::kernels_at(const CpgOutput& o) const {
  Kernels p;
  for (int h = 0; h < kKernels; ++h) p[h] = kernel(o, centres_[h]);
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

void Controller::add_module(const std::string& name, const Behaviour* behaviour,
                            const WeightSet& weights, std::vector<double> params) {
  if (name.empty() || name == "base" || index_of(name) >= 0)
    throw std::invalid_argument("controller: module name '" + name + "' is empty, reserved or taken");
  check_weights(weights, "module '" + name + "'");
  Module m;
  m.weights = weights.weights;
  m.signals.assign(layout_.leg_count(), 0.0);
  if (behaviour) {
    if (params.empty())
      for (const BehaviourParam& p : behaviour->params) params.push_back(p.value);
    if (params.size() != behaviour->params.size())
      throw std::invalid_argument("module '" + name + "': " + std::to_string(params.size()) +
                                  " parameter values for behaviour '" + behaviour->name + "', which has " +
                                  std::to_string(behaviour->params.size()));
    m.filter.emplace(*behaviour, std::move(params), view_);
  } else if (!params.empty()) {
    throw std::invalid_argument("module '" + name + "': parameter values given without a behaviour");
  }
  modules_.push_back(std::move(m));
  contributions_.push_back({name, JointTargets(layout_.joint_count())});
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
    if (!m.filter) continue;
    for (const std::string& name : m.filter->behaviour().inhibits) {
      // Modules that are not loaded are simply not there to silence.
      const int k = index_of(name);
      if (k >= 0) m.inhibits.push_back(k);
    }
  }
}

void Controller::set_enabled(const std::string& name, bool enabled) { module(name).enabled = enabled; }
void Controller::set_activation(const std::string& name, double activation) { module(name).activation = activation; }
void Controller::set_signals(const std::string& name, const LegSignals& s) {
  if (static_cast<int>(s.size()) != layout_.leg_count())
    throw std::invalid_argument("module '" + name + "': " + std::to_string(s.size()) + " signals for " +
                                std::to_string(layout_.leg_count()) + " legs");
  module(name).signals = s;
}
bool Controller::has_module(const std::string& name) const { return index_of(name) >= 0; }

void Controller::reset(int warmup_steps) {
  o_ = kCpgInitial;
  // Until the delay line has filled, lagging legs hold the kernels of the initial state.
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
    std::fill(m.signals.begin(), m.signals.end(), 0.0);
    m.filter->reset();
  }
  for (Contribution& c : contributions_) std::fill(c.value.begin(), c.value.end(), 0.0);
  std::fill(targets_.begin(), targets_.end(), 0.0);
}

void Controller::drive(const std::vector<double>& w, const LegSignals* signals, JointTargets& out) {
  const int size = static_cast<int>(history_.size());
  const int groups = layout_.joints_per_leg();
  for (size_t k = 0; k < delays_.size(); ++k) {
    const Kernels& p = history_[(head_ - delays_[k] + size) % size];
    for (int g = 0; g < groups; ++g) {
      double d = 0;
      for (int h = 0; h < kKernels; ++h) d += p[h] * w[h + kKernels * g];
      dots_[k * groups + g] = d;
    }
  }
  for (int leg = 0; leg < layout_.leg_count(); ++leg)
    for (int g = 0; g < groups; ++g) {
      const double d = dots_[leg_delay_at_[leg] * groups + g];
      out[leg * groups + g] = signals ? (*signals)[leg] * d : d;
    }
}

const JointTargets& Controller::step(const SensorFrame& frame) {
  o_ = osc_.next(o_);
  head_ = (head_ + 1) % static_cast<int>(history_.size());
  history_[head_] = kernels_at(o_);

  const size_t n = modules_.size();
  for (size_t i = 0; i < n; ++i) {
    Module& m = modules_[i];
    if (m.filter) m.filter->step(frame, m.activation, m.signals);
    silenced_[i] = !m.enabled;
  }
  for (const Module& m : modules_)
    if (m.enabled && m.activation > 0.5)
      for (int k : m.inhibits) silenced_[k] = 1;

  drive(base_, nullptr, contributions_[0].value);
  targets_ = contributions_[0].value;
  for (size_t i = 0; i < n; ++i) {
    JointTargets& c = contributions_[i + 1].value;
    if (silenced_[i]) {
      std::fill(c.begin(), c.end(), 0.0);
      continue;
    }
    drive(modules_[i].weights, &modules_[i].signals, c);
    for (size_t j = 0; j < c.size(); ++j) targets_[j] += c[j];
  }
  return targets_;
}

const std::vector<Controller::Contribution>& Controller::contributions() const { return contributions_; }
int Controller::period_steps() const { return period_steps_; }
int Controller::delay_steps(int leg) const { return leg_delay_.at(leg); }
const std::array<CpgOutput, kKernels>& Controller::centres() const { return centres_; }
const CpgOutput& Controller::cpg_output() const { return o_; }
const std::array<double, kKernels>& Controller::kernels() const { return history_[head_]; }

}  // namespace locomod
