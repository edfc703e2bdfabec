// locomod.Controller: a controller file (plus modules) stepped from Python, one sensor frame at
// a time, as a rollout steps it.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "python/bindings.h"
#include "python/sensor_frame.h"
#include "python/shared_plugins.h"
#include "sim/controller_assembly.h"
#include "sim/rollout.h"

namespace py = pybind11;

namespace locomod::python {
namespace {

/// The assembled controller and its robot's name; reset() draws the start phase as a rollout does.
class PythonController {
 public:
  PythonController(const std::string& file, const std::string& robot, const std::vector<std::string>& modules)
      : controller_(make_controller(read_controller_spec(file, modules), *shared_plugins(),
                                    sim::robot_model(robot).layout)
                        .controller) {}
  void reset(uint64_t seed) { controller_.reset(sim::start_draws(seed, 0).warmup_steps); }
  py::array_t<double> step(const py::dict& frame) {
    const JointTargets& t = controller_.step(dict_to_frame(frame));
    return py::array_t<double>(t.size(), t.data());
  }
  void set_activation(const std::string& module, double a) { controller_.set_activation(module, a); }
  void set_enabled(const std::string& module, bool on) { controller_.set_enabled(module, on); }

 private:
  Controller controller_;
};

}  // namespace

void bind_controller(py::module_& m) {
  py::class_<PythonController>(m, "Controller",
                               "A controller file (or one weight set as the base) plus module weight files, stepped "
                               "from Python: step(frame) returns one target per joint (controller convention).")
      .def(py::init<const std::string&, const std::string&, const std::vector<std::string>&>(), py::arg("controller"),
           py::arg("robot") = sim::kDefaultRobot, py::arg("modules") = std::vector<std::string>{})
      .def("reset", &PythonController::reset, py::arg("seed") = 0,
           "Back to the start, with the CPG phase a rollout of this seed starts from.")
      .def("step", &PythonController::step, py::arg("frame"), "Targets for a sensor frame (a dict as Env gives).")
      .def("set_activation", &PythonController::set_activation, py::arg("module"), py::arg("activation"),
           "An advanced module's high-level command (what a scene's waypoint switches, Env's info['switches']).")
      .def("set_enabled", &PythonController::set_enabled, py::arg("module"), py::arg("enabled"),
           "Disable (a sensor fault) or enable a module.");
}

}  // namespace locomod::python
