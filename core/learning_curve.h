// Summaries of learning curves (mean reward per iteration), as the paper and the reference
// logs report them.
#pragma once

#include <vector>

namespace locomod {

/// The first iteration whose value reaches `fraction` of the curve's final improvement over
/// its first value. "Final" is the mean of the last `tail` values, so that one noisy last
/// iteration does not decide it. Returns -1 for an empty curve or one that never improved.
int iterations_to_fraction(const std::vector<double>& curve, double fraction = 0.9, int tail = 5);

/// Mean and sample standard deviation of each column over several curves of equal length
/// (the shortest length when they differ).
struct CurveBand {
  std::vector<double> mean, sd;
};
CurveBand mean_and_sd(const std::vector<std::vector<double>>& curves);

}  // namespace locomod
