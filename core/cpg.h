// The SO(2) oscillator that drives every leg, and the one-period facts derived from it.
#pragma once

#define _USE_MATH_DEFINES
#include <array>
#include <cmath>
#include <vector>

namespace locomod {

/// Oscillator parameters. The paper text gives phi = 0.01 pi, the published experiments ran
/// 0.015 pi (reference code), which is the default here.
struct CpgConfig {
  double alpha = 1.01;
  double phi = 0.015 * M_PI;
};

/// Two CPG outputs (o0, o1).
using CpgOutput = std::array<double, 2>;

/// The initial CPG state of the original implementation.
constexpr CpgOutput kCpgInitial{0.2012, 0.0};

/// One step of o(t+1) = tanh(W o(t)), W = alpha [[cos phi, sin phi], [-sin phi, cos phi]].
class So2Oscillator {
 public:
  explicit So2Oscillator(const CpgConfig& cfg);
  CpgOutput next(const CpgOutput& o) const {
    return {std::tanh(w00_ * o[0] + w01_ * o[1]), std::tanh(-w01_ * o[0] + w00_ * o[1])};
  }

 private:
  double w00_, w01_;
};

/// The limit cycle of an oscillator, measured once: its period and one recorded period of
/// outputs, which is where the RBF centres are sampled.
struct CpgCycle {
  double period = 0;               // steps per cycle, fractional
  std::vector<CpgOutput> samples;  // one period, first sample at the o1 sign change with o0 < 0
};

/// Simulates the oscillator from kCpgInitial past its transient and measures its cycle.
/// Throws std::invalid_argument when cfg does not oscillate (alpha <= 1, phi outside (0, pi)).
CpgCycle measure_cycle(const CpgConfig& cfg);

}  // namespace locomod
