// Percentiles of a runtime's per-step times (how late each step woke, how long it computed).
#pragma once

#include <cstddef>
#include <vector>

namespace locomod::deploy {

/// Samples of one duration, s; percentiles by nearest rank.
class TimingStats {
 public:
  void add(double seconds) { samples_.push_back(seconds); }
  size_t count() const { return samples_.size(); }
  /// p in [0, 100]; 0 without samples.
  double percentile(double p) const;
  double max() const;

 private:
  std::vector<double> samples_;
};

}  // namespace locomod::deploy
