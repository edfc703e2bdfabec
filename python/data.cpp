// Robots, scenes and weight sets as Python objects: what `locomod robot check`, a scene file and
// a weight file hold, weights as numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/weight_set_io.h"
#include "python/bindings.h"
#include "sim/robot_model.h"
#include "sim/scene_loader.h"

namespace py = pybind11;

namespace locomod::python {
namespace {

std::vector<std::string> joint_names(const sim::RobotModel& r) {
  std::vector<std::string> names;
  for (const auto& leg : r.config.legs)
    for (const auto& joint : leg.joints) names.push_back(joint.urdf);
  return names;
}

py::array_t<double> as_array(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

}  // namespace

void bind_data(py::module_& m) {
  py::class_<sim::RobotModel>(m, "Robot", "A robot as robots/NAME.json and its URDF describe it (loaded once, shared).")
      .def_property_readonly("name", [](const sim::RobotModel& r) { return r.config.name; })
      .def_property_readonly("legs", &sim::RobotModel::leg_count)
      .def_property_readonly("joints", &sim::RobotModel::joint_count)
      .def_property_readonly("joint_names", &joint_names,
                             "URDF joint names in controller order: leg by leg, a leg's joint groups in order")
      .def_property_readonly("mass_kg", [](const sim::RobotModel& r) { return r.total_mass; })
      .def_property_readonly("control_hz", [](const sim::RobotModel& r) { return r.config.physics.controller_rate_hz; })
      .def("__repr__", [](const sim::RobotModel& r) {
        return "<locomod.Robot " + r.config.name + ": " + std::to_string(r.leg_count()) + " legs, " +
               std::to_string(r.joint_count()) + " joints>";
      });
  m.def(
      "robot", [](const std::string& name) -> const sim::RobotModel& { return sim::robot_model(name); },
      py::arg("name") = sim::kDefaultRobot, py::return_value_policy::reference,
      "A robot by name (robots/NAME.json on the data search path) or robot file.");

  py::class_<sim::Scene>(m, "Scene", "A scene file loaded with its parameters resolved.")
      .def_readonly("name", &sim::Scene::name)
      .def_readonly("path", &sim::Scene::path)
      .def_readonly("parameters", &sim::Scene::parameters)
      .def("__repr__", [](const sim::Scene& s) { return "<locomod.Scene " + s.name + ">"; });
  m.def(
      "scene",
      [](const std::string& name, const std::map<std::string, double>& set, const std::string& robot) {
        return sim::load_scene(name, set, sim::robot_model(robot).scene_variables());
      },
      py::arg("name"), py::arg("set") = std::map<std::string, double>{}, py::arg("robot") = sim::kDefaultRobot,
      "A scene by name (environments/NAME.json) or file, with parameter overrides as `--set` takes them.");

  py::class_<WeightSet>(m, "WeightSet", "One behaviour's plastic weights and where they came from.")
      .def_readonly("behaviour", &WeightSet::behaviour)
      .def_readonly("robot", &WeightSet::robot)
      .def_readonly("kernels", &WeightSet::kernels)
      .def_readonly("joint_groups", &WeightSet::joint_groups)
      .def_readonly("params", &WeightSet::params)
      .def_property_readonly("weights", [](const WeightSet& w) { return as_array(w.weights); },
                             "The weights as a numpy array (a copy): kernels per joint group, group after group")
      .def_property_readonly("provenance", [](const WeightSet& w) { return to_python(to_json(w)["provenance"]); })
      .def(
          "save", [](const WeightSet& w, const std::string& path) { write_weight_set(path, w); }, py::arg("path"),
          "Writes the set as a locomod weight file.")
      .def("__repr__", [](const WeightSet& w) {
        return "<locomod.WeightSet " + w.behaviour + " (" + w.robot + "), " + std::to_string(w.weights.size()) +
               " weights>";
      });
  m.def("weights", &read_weight_set, py::arg("path"),
        "Reads a weight file (locomod format or an original RL_job_*.json).");
}

}  // namespace locomod::python
