// The modular CPG-RBF network of one robot (paper, Methods: CPG, premotor network, encoding).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/cpg.h"
#include "core/plugin_filter.h"
#include "core/plugin_api.h"
#include "core/types.h"
#include "core/weight_set.h"

namespace locomod {

/// The modular CPG-RBF network of one robot: base weights plus behaviour modules, stepped at
/// 60 Hz. Fixed parts (centres, delay) are computed at construction; step() allocates nothing.
class Controller {
 public:
  explicit Controller(const WeightSet& base, const CpgConfig& cfg = {});

  /// Adds a module. plugin supplies the signal filter, its parameter values are `params`
  /// (plugin defaults when empty); plugin may be nullptr, then set_signals() drives it.
  /// Throws std::invalid_argument on a duplicate name or a wrong parameter count.
  void add_module(const std::string& name, const LocomodPlugin* plugin, const WeightSet& weights,
                  std::vector<double> params = {});
  void remove_module(const std::string& name);
  /// A disabled module's filter keeps running; it only stops contributing.
  void set_enabled(const std::string& name, bool enabled);
  /// Advanced modules' high-level command (default 1), passed to the filter; while > 0.5 the
  /// module silences the modules its plugin's `inhibits` list names.
  void set_activation(const std::string& name, double activation);
  /// Signals of a plugin-less module, held until the next call.
  void set_signals(const std::string& name, const LegSignals& s);
  bool has_module(const std::string& name) const;

  /// Back to the initial CPG state, then warmup_steps oscillator steps (random start phase
  /// when the caller draws warmup_steps from a seed); resets every filter.
  void reset(int warmup_steps);
  /// One control step: filters read the frame, returns 18 targets (controller convention).
  const JointTargets& step(const SensorFrame& frame);

  /// Per module (base first) and per joint, what it added to the last step's targets.
  struct Contribution {
    std::string name;
    JointTargets value;
  };
  const std::vector<Contribution>& contributions() const;

  int period_steps() const;  // oscillator period used for the tripod delay
  int delay_steps() const;   // how far legs 1, 3, 5 lag: round(period / 2)
  /// RBF centres mu_h (one period of the orbit sampled uniformly in phase).
  const std::array<CpgOutput, kKernels>& centres() const;
  /// The last step's CPG output and kernel activations of legs 0, 2, 4 (for plots and tests).
  const CpgOutput& cpg_output() const;
  const std::array<double, kKernels>& kernels() const;

 private:
  using Kernels = std::array<double, kKernels>;
  struct Module {
    std::optional<SignalFilter> filter;  // empty for plugin-less modules
    std::array<double, kWeightsPerSet> weights{};
    std::vector<int> inhibits;  // indices into modules_, rebuilt whenever modules change
    LegSignals signals{};
    double activation = 1.0;
    bool enabled = true;
  };

  int index_of(const std::string& name) const;  // -1 when absent
  Module& module(const std::string& name);
  void relink_inhibitions();
  Kernels kernels_at(const CpgOutput& o) const;

  So2Oscillator osc_;
  int period_steps_ = 0;
  int delay_ = 0;
  std::array<CpgOutput, kKernels> centres_{};
  std::array<double, kWeightsPerSet> base_{};

  CpgOutput o_ = kCpgInitial;
  std::vector<Kernels> history_;  // ring of the last delay_ + 1 kernel vectors
  int head_ = 0;

  std::vector<Module> modules_;
  std::vector<Contribution> contributions_;  // base first, then modules_ in order
  std::vector<char> silenced_;              // per module, scratch of step()
  JointTargets targets_{};
};

}  // namespace locomod
