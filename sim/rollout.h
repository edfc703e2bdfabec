// One rollout: a robot in a scene driven by a controller for a number of seconds, measured.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/controller.h"
#include "core/types.h"
#include "sim/robot_model.h"
#include "sim/rollout_randomisation.h"
#include "sim/scene.h"

namespace locomod::sim {

class Recorder;

/// A change to the controller at a given time: a sensor fault that removes or disables a
/// module, or an advanced module's scheduled activation (Activate/Deactivate).
struct ModuleEvent {
  enum class Action { Remove, Disable, Enable, Activate, Deactivate };
  double time_s = 0;
  Action action = Action::Remove;
  std::string module;
};

/// How to run a rollout. Timing follows the original implementation: the body hangs fixed
/// for hold_s while the legs already move; means and spreads start at settle_s.
struct RolloutOptions {
  double seconds = 6;
  uint64_t seed = 0;
  double hold_s = 1.0;
  double settle_s = 1.3;
  std::vector<ModuleEvent> events;
  bool stop_at_goal = false;  // end once the body is in the scene's goal region: a course is done there
  /// What this rollout draws from its seed beyond the scene (start pose, friction, mass, servos).
  RolloutRandomisation randomise;
  Recorder* recorder = nullptr;  // when set, records every control step (costs nothing when not)
};

/// Metrics, and why the rollout failed (empty when it did not; metrics.failed is then 0).
struct RolloutResult {
  RolloutMetrics metrics{};
  std::string failure;
};

/// What a rollout draws from its seed first, in this order: the CPG's warm-up steps (the
/// original drew 300 + U{1..300}: a random start phase, sim/start_phases.h), then the body's centre-of-mass offset
/// (zero without noise). `locomod run` and `sim-robot` draw the same, so that a session of a seed
/// starts as the rollout of that seed.
struct StartDraws {
  int warmup_steps = 0;
  Eigen::Vector3d com_offset = Eigen::Vector3d::Zero();
};
StartDraws start_draws(uint64_t seed, double com_noise_std);

/// Runs one rollout. Deterministic: the same robot, scene, controller state and options give
/// bit-identical metrics on any thread. A physics blow-up ends it with metrics.failed = 1.
/// Throws std::invalid_argument for an event naming a module the controller does not have.
RolloutResult run_rollout(const RobotModel& robot, const Scene& scene, Controller& controller,
                          const RolloutOptions& options);

}  // namespace locomod::sim
