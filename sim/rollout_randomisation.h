// Per-rollout randomisation of what the robot meets beyond the scene's own parameters: where it
// starts, how slippery the world is, its body's mass and centre of mass, its servos' gains and
// latency. Each rollout draws its own from its seed, so a controller learned or scored under
// it must cope with all of them and a run still repeats bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/scene.h"

namespace locomod::sim {

/// The bounds each rollout draws from, uniformly. Defaults draw nothing: a rollout without
/// randomisation runs exactly as before it existed.
struct RolloutRandomisation {
  double start_xy_m = 0;       // start x and y each moved within [-v, v]
  double start_yaw_deg = 0;    // start yaw turned within [-v, v]
  std::array<double, 2> friction_scale{1, 1};    // every scene surface's friction times [lo, hi]
  std::array<double, 2> mass_scale{1, 1};        // the body link's mass and inertia times [lo, hi]
  double com_offset_m = 0;     // the body's centre of mass moved within [-v, v] on each axis
  std::array<double, 2> servo_gain_scale{1, 1};  // every servo's kp and kd times [lo, hi]
  std::array<int, 2> servo_latency_steps{0, 0};  // targets reach the servos [lo, hi] control periods late
  // Each named module is disabled for the whole rollout with its probability, so that a module
  // learned beside it also works without it (a sensor fault, or a course that switches it off).
  std::vector<std::pair<std::string, double>> modules_off;

  /// True when some rollout would differ from an unrandomised one.
  bool any() const;
  bool operator==(const RolloutRandomisation& o) const;
};

/// What changes in the robot itself, drawn for one rollout (identity by default).
struct RobotVariation {
  std::array<double, 3> com_offset{0, 0, 0};  // added to the scene's CoM noise, m
  double body_mass_scale = 1;
  double servo_gain_scale = 1;
  int servo_latency_steps = 0;
};

/// One rollout's draw.
struct RolloutVariation {
  double start_dx = 0, start_dy = 0, start_dyaw_rad = 0;
  double friction_scale = 1;
  RobotVariation robot;
  std::vector<std::string> modules_off;  // disabled from the start
};

/// The draw of the rollout with this seed: a pure function of (bounds, seed), the same on every
/// machine, each quantity from a stream of its own (also independent of the CPG's start phase,
/// which the same seed fixes), so one bound's change leaves the others' draws as they were.
RolloutVariation draw_variation(const RolloutRandomisation& bounds, uint64_t seed);

/// The scene with the variation's start pose and friction applied.
Scene varied_scene(const Scene& scene, const RolloutVariation& v);

/// A bad field of a "randomise" object: its full name and what was expected.
using RandomisationProblem = std::pair<std::string, std::string>;

/// Reads a "randomise" object ({"start_xy_m": 0.05, "friction_scale": [0.8, 1.2],
/// "modules_off": {"posture": 0.5}, ...}); every
/// bad field is added to `problems` named `field`.KEY with its stated bounds (unknown keys too).
RolloutRandomisation randomisation_from_json(const nlohmann::json& j, const std::string& field,
                                             std::vector<RandomisationProblem>& problems);
/// Only the keys that draw something: {} when nothing is randomised.
nlohmann::json to_json(const RolloutRandomisation& r);

}  // namespace locomod::sim
