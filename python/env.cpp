// locomod.Env: a robot in a scene stepped by joint targets from Python (Gymnasium's reset/step),
// the same physics, sensors and metrics as a rollout, so that anyone's controller can drive it.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "core/metrics_json.h"
#include "python/bindings.h"
#include "python/sensor_frame.h"
#include "sim/metrics.h"
#include "sim/robot_in_scene.h"
#include "sim/rollout.h"
#include "sim/scene_loader.h"
#include "sim/waypoints.h"

namespace py = pybind11;

namespace locomod::python {
namespace {

/// One episode at a time. The order of reads, placing and steps is run_rollout's: a controller
/// fed the observations returns the targets it would in a rollout, and metrics() is the rollout's.
class Env {
 public:
  Env(const std::string& robot, const std::string& scene, const std::map<std::string, double>& set, double seconds)
      : robot_(sim::robot_model(robot)),
        scene_(sim::load_scene(scene, set, robot_.scene_variables())),
        max_steps_(seconds > 0 ? static_cast<int>(std::lround(seconds * robot_.config.physics.controller_rate_hz)) : 0) {}

  py::tuple reset(uint64_t seed) {
    const sim::StartDraws start = sim::start_draws(seed, scene_.com_noise_std);
    world_ = std::make_unique<sim::RobotInScene>(robot_, scene_, start.com_offset);
    tracker_.emplace(scene_);
    switches_ = py::list();
    tracker_->prime(record_switch());
    const Eigen::Vector3d hanging = world_->hang();
    target_ = tracker_->update(0.0, hanging.x(), hanging.y(), record_switch());
    obs_ = world_->read_hanging(target_);
    metrics_.reset();
    steps_ = 0;
    failure_.clear();
    return py::make_tuple(frame_to_dict(obs_.frame), info());
  }

  py::tuple step(const std::vector<double>& targets) {
    if (!world_) throw std::logic_error("Env.step before Env.reset");
    if (!failure_.empty()) throw std::logic_error("Env.step after the episode ended (" + failure_ + "): reset first");
    if (static_cast<int>(targets.size()) != robot_.joint_count())
      throw std::invalid_argument("Env.step: " + std::to_string(targets.size()) + " targets, robot '" +
                                  robot_.config.name + "' has " + std::to_string(robot_.joint_count()) + " joints");
    robot_.to_sim(targets, q_);
    if (!metrics_) {  // the first targets place the robot, as a rollout's do
      world_->place(q_);
      obs_ = world_->read(0.0, target_);
      metrics_.emplace(obs_, world_->ground_z(), kSettleS, scene_.goal);
    }
    metrics_->add(obs_);
    const double before = obs_.frame.position[0];
    switches_ = py::list();
    failure_ = world_->advance(time(), q_, kHoldS);
    ++steps_;
    if (failure_.empty()) {
      target_ = tracker_->update(time(), obs_.frame.position[0], obs_.frame.position[1], record_switch());
      obs_ = world_->read(time(), target_);
    }
    const bool truncated = max_steps_ > 0 && steps_ >= max_steps_;
    return py::make_tuple(frame_to_dict(obs_.frame), obs_.frame.position[0] - before, !failure_.empty(), truncated,
                          info());
  }

  py::object metrics() const {
    if (!metrics_) throw std::logic_error("Env.metrics before the first step");
    RolloutMetrics m = metrics_->finish(obs_, steps_);
    m.duration_s = time();
    m.failed = failure_.empty() ? 0 : 1;
    return to_python(to_json(m));
  }

  double control_dt() const { return 1.0 / robot_.config.physics.controller_rate_hz; }
  int joints() const { return robot_.joint_count(); }

 private:
  static constexpr double kHoldS = 1.0, kSettleS = 1.3;  // sim::RolloutOptions' defaults

  double time() const { return steps_ * world_->control_dt(); }
  sim::ModuleSwitch record_switch() {
    return [this](const std::string& module, double a) { switches_.append(py::make_tuple(module, a)); };
  }
  py::dict info() const {
    py::dict d;
    d["time_s"] = time();
    d["switches"] = switches_;
    d["failure"] = failure_;
    d["tilt"] = obs_.tilt;
    return d;
  }

  const sim::RobotModel& robot_;
  sim::Scene scene_;
  int max_steps_ = 0;
  std::unique_ptr<sim::RobotInScene> world_;
  std::optional<sim::WaypointTracker> tracker_;
  std::optional<sim::MetricsAccumulator> metrics_;
  const sim::SceneWaypoint* target_ = nullptr;
  sim::Observation obs_;
  std::vector<double> q_;
  int steps_ = 0;
  std::string failure_;
  py::list switches_;
};

}  // namespace

void bind_env(py::module_& m) {
  py::class_<Env>(m, "Env",
                  "A robot in a scene, stepped by joint targets (controller convention, one per joint): "
                  "reset(seed) -> (frame, info); step(targets) -> (frame, reward, terminated, truncated, info). "
                  "The reward is the body's progress along x in that step; metrics() gives the rollout's metrics.")
      .def(py::init<const std::string&, const std::string&, const std::map<std::string, double>&, double>(),
           py::arg("robot") = sim::kDefaultRobot, py::arg("scene") = "base",
           py::arg("set") = std::map<std::string, double>{}, py::arg("seconds") = 0.0)
      .def("reset", &Env::reset, py::arg("seed") = 0)
      .def("step", &Env::step, py::arg("targets"))
      .def("metrics", &Env::metrics)
      .def_property_readonly("control_dt", &Env::control_dt)
      .def_property_readonly("joints", &Env::joints);
}

}  // namespace locomod::python
