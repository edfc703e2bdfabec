// The parts of the `locomod` Python module, each bound in its own file; module.cpp composes them.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace locomod::python {

/// A JSON value as the Python object json.loads would give (dicts, lists, floats, ...).
pybind11::object to_python(const nlohmann::json& j);
/// A Python object (dict, list, str, number, bool, None) as JSON; TypeError for anything else.
nlohmann::json to_json_value(const pybind11::handle& o);

void bind_data(pybind11::module_& m);      // robots, scenes, weight sets
void bind_rollout(pybind11::module_& m);   // rollout()
void bind_training(pybind11::module_& m);  // train(), evaluate()
void bind_controller(pybind11::module_& m);  // Controller
void bind_env(pybind11::module_& m);         // Env

}  // namespace locomod::python
