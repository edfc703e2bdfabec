#include "server/evaluation/wilson_interval.h"

#include <algorithm>
#include <cmath>

namespace locomod {

RateInterval wilson_interval(int successes, int trials, double z) {
  if (trials <= 0) return {0, 1};
  const double n = trials, p = static_cast<double>(successes) / trials, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  // At 0/n and n/n one end is 0 or 1 exactly; rounding must not push it past.
  return {std::max(0.0, successes == 0 ? 0.0 : centre - half),
          std::min(1.0, successes == trials ? 1.0 : centre + half)};
}

}  // namespace locomod
