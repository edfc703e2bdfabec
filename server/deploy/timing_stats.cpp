#include "server/deploy/timing_stats.h"

#include <algorithm>
#include <cmath>

namespace locomod::deploy {

double TimingStats::percentile(double p) const {
  if (samples_.empty()) return 0;
  std::vector<double> sorted = samples_;
  const size_t rank = static_cast<size_t>(std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * double(sorted.size())));
  const size_t i = rank == 0 ? 0 : rank - 1;
  std::nth_element(sorted.begin(), sorted.begin() + long(i), sorted.end());
  return sorted[i];
}

double TimingStats::max() const { return samples_.empty() ? 0 : *std::max_element(samples_.begin(), samples_.end()); }

}  // namespace locomod::deploy
