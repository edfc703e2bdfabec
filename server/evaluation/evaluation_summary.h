// Per controller, case and sweep point: success rate and mean +- SD of the main metrics.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"
#include "server/evaluation/evaluation_runner.h"
#include "server/evaluation/wilson_interval.h"

namespace locomod {

/// A rollout succeeded when the body reached the scene's goal, did not fall and the physics
/// stayed sane.
bool rollout_succeeded(const RolloutMetrics& m);

/// Mean and sample standard deviation (0 for fewer than two values) of one metric.
struct MetricStats {
  double mean = 0, sd = 0;
};

/// The rollouts of one controller in one case at one sweep point, summarised: the success rate
/// with its 95 % Wilson interval. Metric statistics leave out rollouts whose physics failed
/// (their metrics mean nothing).
struct EvalGroup {
  size_t controller = 0, case_index = 0, point = 0;
  int rollouts = 0, successes = 0, failed = 0;
  double success_rate = 0;
  RateInterval success_ci95;
  std::vector<std::pair<std::string, MetricStats>> metrics;  // summary_metrics() order
};

/// One group per (controller, case, point) that has rollouts, in plan order.
std::vector<EvalGroup> summarise(const std::vector<EvalRollout>& rollouts);

}  // namespace locomod
