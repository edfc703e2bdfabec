// A short real recording (sim::Recorder's format) for the replay and recording tests.
#pragma once

#include <nlohmann/json.hpp>

#include "evaluation_test_support.h"
#include "sim/recorder.h"
#include "sim/robot_model.h"
#include "sim/rollout.h"
#include "sim/scene_loader.h"

namespace locomod::test {

/// `seconds` of the test gait plus one module with fixed signals, in the obstacle scene.
inline nlohmann::json short_recording(double seconds = 0.5) {
  const sim::RobotModel& morf = sim::robot_model("morf");
  Controller c(walking_weights(), morf.layout);
  c.add_module("obstacle", nullptr, module_weights("obstacle"));
  c.set_signals("obstacle", {1, 1, 1, 1, 1, 1});
  sim::Recorder rec;
  sim::RolloutOptions o;
  o.seconds = seconds;
  o.recorder = &rec;
  sim::run_rollout(morf, sim::load_scene("obstacle", {}, morf.scene_variables()), c, o);
  return rec.to_json();
}

}  // namespace locomod::test
