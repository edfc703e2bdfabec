// locomod.rollout(): one rollout as `locomod rollout --json` runs it, with the traces when asked.
#include <pybind11/stl.h>

#include "python/bindings.h"
#include "python/shared_plugins.h"
#include "server/execution/rollout_request.h"
#include "sim/recorder.h"

namespace py = pybind11;

namespace locomod::python {
namespace {

/// The recording's frames as numpy arrays, one per quantity, stacked over time: t (N), targets
/// and positions (N x joints), poses (N x links x 7), and every sensor reading.
py::dict traces(const nlohmann::json& recording) {
  nlohmann::json columns = nlohmann::json::object();
  for (const auto& frame : recording["frames"]) {
    for (const char* key : {"t", "targets", "positions", "poses"}) columns[key].push_back(frame[key]);
    for (const auto& [name, value] : frame["sensors"].items()) columns[name].push_back(value);
  }
  const py::object asarray = py::module_::import("numpy").attr("asarray");
  py::dict out;
  for (const auto& [name, values] : columns.items()) out[py::str(name)] = asarray(to_python(values));
  return out;
}

py::object rollout(const std::string& controller, const std::string& scene, const std::string& robot,
                   const std::vector<std::string>& modules, double seconds, uint64_t seed,
                   const std::map<std::string, double>& set, const std::vector<std::pair<std::string, double>>& remove,
                   bool stop_at_goal, bool with_traces) {
  RolloutRequest request;
  request.controller = controller;
  request.scene = scene;
  request.robot = robot;
  request.modules = modules;
  request.seconds = seconds;
  request.seed = seed;
  request.overrides = set;
  request.stop_at_goal = stop_at_goal;
  for (const auto& [module, t] : remove) request.removals.push_back({t, sim::ModuleEvent::Action::Remove, module});
  sim::Recorder recorder;
  nlohmann::json result, recording;
  {
    py::gil_scoped_release free;  // other Python threads run their own rollouts meanwhile
    result = run_rollout_request(request, *shared_plugins(), with_traces ? &recorder : nullptr).to_json();
    if (with_traces) recording = recorder.to_json();
  }
  py::dict out = to_python(result);
  if (with_traces) out["traces"] = traces(recording);
  return std::move(out);
}

}  // namespace

void bind_rollout(py::module_& m) {
  m.def("rollout", &rollout, py::arg("controller"), py::arg("scene"), py::arg("robot") = sim::kDefaultRobot,
        py::arg("modules") = std::vector<std::string>{}, py::arg("seconds") = 6.0, py::arg("seed") = 0,
        py::arg("set") = std::map<std::string, double>{},
        py::arg("remove") = std::vector<std::pair<std::string, double>>{}, py::arg("stop_at_goal") = false,
        py::arg("traces") = false,
        "One rollout of a controller file (or one weight set as the base) plus module weight files in a scene.\n"
        "Returns the metrics, 'failure', 'scene', 'seed' and 'rewards' as `locomod rollout --json` prints them;\n"
        "with traces=True also 'traces': numpy arrays of every control step. `remove` lists (module, seconds)\n"
        "sensor faults; `set` overrides scene parameters. The GIL is released while the rollout runs.");
}

}  // namespace locomod::python
