// Running an evaluation plan: every controller x case x sweep point x seed, on a thread pool.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plugin_registry.h"
#include "core/types.h"
#include "server/evaluation/evaluation_plan.h"
#include "server/execution/thread_pool.h"
#include "sim/recorder.h"

namespace locomod {

/// One rollout of an evaluation: which controller, case, sweep point and seed, and what it
/// measured.
struct EvalRollout {
  size_t controller = 0;  // index into plan.controllers()
  size_t case_index = 0;
  size_t point = 0;  // index into plan.cases[case_index].points()
  uint64_t seed = 0;
  RolloutMetrics metrics{};
  std::string failure;  // empty unless physics blew up, the robot fell off or the rollout threw
  std::shared_ptr<const sim::Recorder> recording;  // set when the case records this seed
  nlohmann::json rewards{};  // each behaviour's reward and terms (rewards_json); empty when failed
};

/// Told after every finished rollout (calls are serialised; the order follows completion).
using EvalProgress = std::function<void(size_t done, size_t total, const EvalRollout& rollout)>;

/// Runs every rollout of the plan and returns them in plan order (controller, case, point,
/// seed). The seed of a rollout is the plan's seed itself, so results do not depend on the
/// pool's size or schedule. Modules named by a case's "without" or "remove_at" must exist in
/// the plan's controller (a baseline that lacks them simply runs without them); otherwise
/// throws std::runtime_error naming the plan and the field.
std::vector<EvalRollout> run_evaluation(const EvalPlan& plan, const PluginRegistry& plugins, ThreadPool& pool,
                                        const EvalProgress& progress = {});

}  // namespace locomod
