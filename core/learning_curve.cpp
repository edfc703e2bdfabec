#include "core/learning_curve.h"

#include <algorithm>
#include <cmath>

namespace locomod {

int iterations_to_fraction(const std::vector<double>& curve, double fraction, int tail) {
  if (curve.empty()) return -1;
  const int n = static_cast<int>(curve.size());
  const int t = std::clamp(tail, 1, n);
  double final_value = 0;
  for (int i = n - t; i < n; ++i) final_value += curve[i] / t;
  const double improvement = final_value - curve.front();
  if (!(improvement > 0)) return -1;
  const double threshold = curve.front() + fraction * improvement;
  for (int i = 0; i < n; ++i)
    if (curve[i] >= threshold) return i;
  return -1;
}

CurveBand mean_and_sd(const std::vector<std::vector<double>>& curves) {
  CurveBand band;
  if (curves.empty()) return band;
  size_t len = curves.front().size();
  for (const auto& c : curves) len = std::min(len, c.size());
  band.mean.assign(len, 0);
  band.sd.assign(len, 0);
  const double n = static_cast<double>(curves.size());
  for (size_t i = 0; i < len; ++i) {
    for (const auto& c : curves) band.mean[i] += c[i] / n;
    if (curves.size() > 1) {
      for (const auto& c : curves) band.sd[i] += (c[i] - band.mean[i]) * (c[i] - band.mean[i]);
      band.sd[i] = std::sqrt(band.sd[i] / (n - 1));
    }
  }
  return band;
}

}  // namespace locomod
