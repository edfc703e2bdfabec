// JSON to and from Python objects, through the json module so that numbers and nesting match
// json.loads exactly.
#include <pybind11/pybind11.h>

#include "python/bindings.h"

namespace py = pybind11;

namespace locomod::python {

py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

nlohmann::json to_json_value(const py::handle& o) {
  const std::string text = py::str(py::module_::import("json").attr("dumps")(o));
  return nlohmann::json::parse(text);
}

}  // namespace locomod::python
