// Reads a scene file (environments/*.json, format "locomod.scene" version 1; docs/scenes.md)
// into a Scene, substituting its named parameters and any command-line overrides.
#pragma once

#include <map>
#include <string>
#include <utility>

#include "sim/scene.h"

namespace locomod::sim {

/// Named parameter values given on a command line (`--set name=value`), applied over defaults.
using SceneOverrides = std::map<std::string, double>;

/// Quantities of the robot a scene is loaded for, by name ("robot_head_x", ...: see
/// RobotModel::scene_variables()), usable in the scene's expressions.
using SceneRobot = std::map<std::string, double>;

/// Loads and validates a scene; a bare name ("obstacle") means
/// <LOCOMOD_HOME>/environments/obstacle.json (core/home.h). A scene with `"extends": "other.json"`
/// is that file (named relative to it) with each of its own top-level keys put in place of the
/// other's. Throws std::runtime_error naming
/// the file and the field ("environments/obstacle.json: bodies[2].size: expected 3 numbers")
/// for bad JSON, a wrong format or version, an unknown key, body type or parameter, or a bad
/// number (also an expression using a robot quantity when no robot is given).
Scene load_scene(const std::string& name_or_path, const SceneOverrides& overrides = {}, const SceneRobot& robot = {});

/// Parses one `--set` argument "name=value" (value a plain number); throws std::runtime_error
/// naming the argument otherwise.
std::pair<std::string, double> parse_scene_override(const std::string& assignment);

}  // namespace locomod::sim
