#include "core/cpg.h"

#include <stdexcept>
#include <string>

namespace locomod {

namespace {
// Steps simulated before measuring: the orbit from kCpgInitial is within rounding of its limit
// cycle long before this for any oscillating (alpha, phi) of interest.
constexpr int kTransientSteps = 5000;
// Cycles averaged for the period, so that the fractional period is exact to well below a step.
constexpr int kMeasuredCycles = 20;
// A runaway slow oscillator (phi -> 0) must not loop forever.
constexpr int kMaxStepsPerCycle = 100000;

// The time (fractional step) at which o1 changes sign with o0 < 0, within step t -> t + 1.
bool crosses(const CpgOutput& a, const CpgOutput& b, double t, double* at) {
  if (a[0] >= 0 || b[0] >= 0 || (a[1] < 0) == (b[1] < 0)) return false;
  *at = t + a[1] / (a[1] - b[1]);
  return true;
}
}  // namespace

So2Oscillator::So2Oscillator(const CpgConfig& cfg)
    : w00_(cfg.alpha * std::cos(cfg.phi)), w01_(cfg.alpha * std::sin(cfg.phi)) {}

CpgCycle measure_cycle(const CpgConfig& cfg) {
  if (!(cfg.alpha > 1.0) || !(cfg.phi > 0.0) || !(cfg.phi < M_PI))
    throw std::invalid_argument("CPG config: needs alpha > 1 and 0 < phi < pi to oscillate (alpha " +
                                std::to_string(cfg.alpha) + ", phi " + std::to_string(cfg.phi) + ")");
  const So2Oscillator osc(cfg);
  CpgOutput o = kCpgInitial;
  for (int t = 0; t < kTransientSteps; ++t) o = osc.next(o);

  CpgCycle cycle;
  double first = -1, last = -1;
  int crossings = 0;
  const int max_steps = kMaxStepsPerCycle * (kMeasuredCycles + 1);
  for (int t = 0; t < max_steps && crossings <= kMeasuredCycles; ++t) {
    const CpgOutput n = osc.next(o);
    double at = 0;
    if (crosses(o, n, t, &at)) {
      if (crossings == 0) first = at;
      last = at;
      ++crossings;
    }
    // One period of samples starting right after the first crossing (+1 spare for rounding).
    if (crossings == 1 && cycle.samples.size() < static_cast<size_t>(kMaxStepsPerCycle))
      cycle.samples.push_back(n);
    o = n;
  }
  if (crossings <= kMeasuredCycles)
    throw std::invalid_argument("CPG config: no periodic orbit found (phi " + std::to_string(cfg.phi) + ")");
  cycle.period = (last - first) / kMeasuredCycles;
  return cycle;
}

}  // namespace locomod
