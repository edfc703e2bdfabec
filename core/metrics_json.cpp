#include "core/metrics_json.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace locomod {

namespace {
using M = RolloutMetrics;
const std::pair<const char*, double M::*> kNumbers[] = {
    {"duration_s", &M::duration_s},
    {"distance_m", &M::distance_m},
    {"distance_before_drop_m", &M::distance_before_drop_m},
    {"lateral_m", &M::lateral_m},
    {"heading_change_deg", &M::heading_change_deg},
    {"heading_abs_mean_deg", &M::heading_abs_mean_deg},
    {"heading_std_deg", &M::heading_std_deg},
    {"heading_error_deg", &M::heading_error_deg},
    {"heading_error_abs_mean_deg", &M::heading_error_abs_mean_deg},
    {"height_mean_m", &M::height_mean_m},
    {"height_std_m", &M::height_std_m},
    {"height_final_m", &M::height_final_m},
    {"height_gained_m", &M::height_gained_m},
    {"tilt_abs_mean_deg", &M::tilt_abs_mean_deg},
    {"tilt_std_deg", &M::tilt_std_deg},
    {"roll_abs_mean_deg", &M::roll_abs_mean_deg},
    {"roll_std_deg", &M::roll_std_deg},
    {"pitch_abs_mean_deg", &M::pitch_abs_mean_deg},
    {"pitch_std_deg", &M::pitch_std_deg},
    {"slip", &M::slip},
    {"width_mean_m", &M::width_mean_m},
    {"width_max_m", &M::width_max_m},
    {"height_box_mean_m", &M::height_box_mean_m},
    {"height_max_m", &M::height_max_m},
    {"obstacle_touch", &M::obstacle_touch},
    {"optic_hit_fraction", &M::optic_hit_fraction},
    {"tilt_max_deg", &M::tilt_max_deg},
};
const std::pair<const char*, int32_t M::*> kFlags[] = {
    {"reached_goal", &M::reached_goal}, {"fell", &M::fell}, {"failed", &M::failed}};
}  // namespace

std::vector<std::pair<std::string, double>> metric_values(const RolloutMetrics& m) {
  std::vector<std::pair<std::string, double>> values;
  for (const auto& [name, field] : kNumbers) values.emplace_back(name, m.*field);
  for (const auto& [name, field] : kFlags) values.emplace_back(name, m.*field);
  values.emplace_back("steps", m.steps);
  for (int i = 0; i < 3; ++i) values.emplace_back(std::string("final_") + "xyz"[i], m.final_position[i]);
  return values;
}

nlohmann::json to_json(const RolloutMetrics& m) {
  nlohmann::json j;
  // A blown-up rollout may hold NaN, which JSON cannot: it travels as null.
  for (const auto& [name, field] : kNumbers) j[name] = std::isfinite(m.*field) ? nlohmann::json(m.*field) : nlohmann::json();
  j["steps"] = m.steps;
  j["final_position"] = nlohmann::json::array();
  for (double x : m.final_position) j["final_position"].push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json());
  for (const auto& [name, field] : kFlags) j[name] = m.*field != 0;
  return j;
}

RolloutMetrics metrics_from_json(const nlohmann::json& j) {
  RolloutMetrics m{};
  try {
    for (const auto& [name, field] : kNumbers) {
      const nlohmann::json& v = j.at(name);
      m.*field = v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
    }
    m.steps = j.at("steps").get<int32_t>();
    for (int i = 0; i < 3; ++i) {
      const nlohmann::json& v = j.at("final_position").at(i);
      m.final_position[i] = v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
    }
    for (const auto& [name, field] : kFlags) m.*field = j.at(name).get<bool>() ? 1 : 0;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("rollout metrics: ") + e.what());
  }
  return m;
}

}  // namespace locomod
