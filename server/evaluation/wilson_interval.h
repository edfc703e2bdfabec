// The 95 % Wilson score interval of a success rate: what k successes in n rollouts say about
// the rate, which the bare rate k/n does not (36/40 and 9/10 are both 90 %).
#pragma once

namespace locomod {

/// A closed interval of rates in [0, 1].
struct RateInterval {
  double lo = 0, hi = 1;
};

/// The Wilson score interval of `successes` out of `trials` at the normal quantile z (1.96 for
/// 95 %). Unlike p +- z*sqrt(p(1-p)/n) it stays inside [0, 1] and is not empty at 0/n or n/n.
/// No trials say nothing: [0, 1].
RateInterval wilson_interval(int successes, int trials, double z = 1.959963984540054);

}  // namespace locomod
