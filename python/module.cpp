// PYBIND11_MODULE(locomod): the same objects as the command line, from Python (docs/python.md).
#include "python/bindings.h"

namespace py = pybind11;

PYBIND11_MODULE(locomod, m) {
  m.doc() = "locomod: learn and run modular CPG-RBF locomotion controllers in Bullet (docs/python.md)";
  m.attr("__version__") = LOCOMOD_VERSION;
  locomod::python::bind_data(m);
  locomod::python::bind_rollout(m);
  locomod::python::bind_training(m);
  locomod::python::bind_controller(m);
  locomod::python::bind_env(m);
}
