#include "python/sensor_frame.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <vector>

namespace py = pybind11;

namespace locomod::python {

py::dict frame_to_dict(const SensorFrame& f) {
  py::dict d;
  d["time_s"] = f.time_s;
  d["roll"] = f.roll;
  d["pitch"] = f.pitch;
  d["yaw"] = f.yaw;
  d["position"] = py::array_t<double>(3, f.position);
  d["velocity"] = py::array_t<double>(3, f.velocity);
  d["has_target"] = f.has_target != 0;
  d["heading_error"] = f.heading_error;
  d["optic_distance"] = f.optic_distance;
  d["optic_hit"] = f.optic_hit != 0;
  d["foot_contact"] = py::array_t<int32_t>(f.leg_count, f.foot_contact);
  d["foot_slip_speed"] = py::array_t<double>(f.leg_count, f.foot_slip_speed);
  return d;
}

SensorFrame dict_to_frame(const py::dict& d) {
  SensorFrame f{};
  f.time_s = d["time_s"].cast<double>();
  f.roll = d["roll"].cast<double>();
  f.pitch = d["pitch"].cast<double>();
  f.yaw = d["yaw"].cast<double>();
  const auto position = d["position"].cast<std::vector<double>>(), velocity = d["velocity"].cast<std::vector<double>>();
  if (position.size() != 3 || velocity.size() != 3) throw std::invalid_argument("position and velocity: 3 numbers each");
  for (int i = 0; i < 3; ++i) f.position[i] = position[i], f.velocity[i] = velocity[i];
  f.has_target = d["has_target"].cast<bool>();
  f.heading_error = d["heading_error"].cast<double>();
  f.optic_distance = d["optic_distance"].cast<double>();
  f.optic_hit = d["optic_hit"].cast<bool>();
  const auto contact = d["foot_contact"].cast<std::vector<int32_t>>();
  const auto slip = d["foot_slip_speed"].cast<std::vector<double>>();
  if (contact.size() != slip.size() || contact.size() > LOCOMOD_MAX_LEGS)
    throw std::invalid_argument("foot_contact and foot_slip_speed: one entry per leg, at most " +
                                std::to_string(LOCOMOD_MAX_LEGS));
  f.leg_count = static_cast<uint32_t>(contact.size());
  for (size_t l = 0; l < contact.size(); ++l) f.foot_contact[l] = contact[l], f.foot_slip_speed[l] = slip[l];
  return f;
}

}  // namespace locomod::python
