// The modular CPG-RBF network of one robot (paper, Methods: CPG, premotor network, encoding).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/cpg.h"
#include "core/behaviour.h"
#include "core/plugin_filter.h"
#include "core/robot_layout.h"
#include "core/types.h"
#include "core/weight_set.h"

namespace locomod {

/// The mean over one CPG period of the kernels' sum: a joint whose weights all hold w stands at
/// about w times this (with the default CPG, 6.24).
double mean_kernel_sum(const CpgConfig& cfg = {});

/// The modular CPG-RBF network of one robot: base weights plus behaviour modules, stepped at
/// 60 Hz. Each leg runs the shared weights on kernels delayed by its gait phase. Fixed parts
/// (centres, delays) are computed at construction; step() allocates nothing.
class Controller {
 public:
  /// Throws std::invalid_argument when the layout is unusable or the base does not fit it.
  Controller(const WeightSet& base, const RobotLayout& layout, const CpgConfig& cfg = {});

  /// Adds a module. behaviour supplies the signal filter, its parameter values are `params`
  /// (its defaults when empty); behaviour may be nullptr, then set_signals() drives it.
  /// Throws std::invalid_argument on a duplicate name or a wrong parameter count.
  void add_module(const std::string& name, const Behaviour* behaviour, const WeightSet& weights,
                  std::vector<double> params = {});
  void remove_module(const std::string& name);
  /// A disabled module's filter keeps running; it only stops contributing.
  void set_enabled(const std::string& name, bool enabled);
  /// Advanced modules' high-level command (default 1), passed to the filter; while > 0.5 the
  /// module silences the modules its behaviour's `inhibits` list names.
  void set_activation(const std::string& name, double activation);
  /// Signals of a plugin-less module, held until the next call.
  void set_signals(const std::string& name, const LegSignals& s);
  bool has_module(const std::string& name) const;

  /// Back to the initial CPG state, then warmup_steps oscillator steps (random start phase
  /// when the caller draws warmup_steps from a seed); resets every filter.
  void reset(int warmup_steps);
  /// One control step: filters read the frame, returns one target per joint (controller
  /// convention, layout order).
  const JointTargets& step(const SensorFrame& frame);

  /// Per module (base first) and per joint, what it added to the last step's targets.
  struct Contribution {
    std::string name;
    JointTargets value;
  };
  const std::vector<Contribution>& contributions() const;

  int period_steps() const;  // oscillator period the gait phases are fractions of
  /// How many control steps `leg` lags: round(phase x period).
  int delay_steps(int leg) const;
  const RobotLayout& layout() const { return layout_; }
  /// RBF centres mu_h (one period of the orbit sampled uniformly in phase).
  const std::array<CpgOutput, kKernels>& centres() const;
  /// The last step's CPG output and the kernel activations of a leg of phase 0 (plots, tests).
  const CpgOutput& cpg_output() const;
  const std::array<double, kKernels>& kernels() const;

 private:
  using Kernels = std::array<double, kKernels>;
  struct Module {
    std::optional<SignalFilter> filter;  // empty for plugin-less modules
    std::vector<double> weights;
    std::vector<int> inhibits;  // indices into modules_, rebuilt whenever modules change
    LegSignals signals{};
    double activation = 1.0;
    bool enabled = true;
  };

  int index_of(const std::string& name) const;  // -1 when absent
  Module& module(const std::string& name);
  void relink_inhibitions();
  Kernels kernels_at(const CpgOutput& o) const;

  void check_weights(const WeightSet& w, const std::string& what) const;
  /// targets[j] (+)= scale(leg) x the weights' output for joint j, leg by leg.
  void drive(const std::vector<double>& weights, const LegSignals* signals, JointTargets& out);

  RobotLayout layout_;
  std::shared_ptr<const RobotView> view_;  // shared with the filters, which may outlive a copy
  So2Oscillator osc_;
  int period_steps_ = 0;
  std::vector<int> leg_delay_;     // per leg, control steps
  std::vector<int> delays_;        // the distinct values of leg_delay_
  std::vector<int> leg_delay_at_;  // per leg, index into delays_
  std::array<CpgOutput, kKernels> centres_{};
  std::vector<double> base_;
  std::vector<double> dots_;       // scratch of drive(): per distinct delay and joint group

  CpgOutput o_ = kCpgInitial;
  std::vector<Kernels> history_;  // ring of the last (largest delay + 1) kernel vectors
  int head_ = 0;

  std::vector<Module> modules_;
  std::vector<Contribution> contributions_;  // base first, then modules_ in order
  std::vector<char> silenced_;              // per module, scratch of step()
  JointTargets targets_{};
};

}  // namespace locomod
