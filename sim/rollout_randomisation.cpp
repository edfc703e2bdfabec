#include "sim/rollout_randomisation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace locomod::sim {

namespace {

uint64_t splitmix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// The quantities drawn, each a stream of its own; new ones go at the end so that old draws stay.
enum Stream { kStartX, kStartY, kStartYaw, kFriction, kMass, kComX, kComY, kComZ, kGain, kLatency, kModuleOff };

/// Uniform in [0, 1) from the rollout's seed and one stream.
double uniform(uint64_t seed, Stream s) {
  return double(splitmix(splitmix(seed) ^ (0xD1B54A32D192ED03ull * (uint64_t(s) + 1))) >> 11) * 0x1.0p-53;
}

/// Uniform in [0, 1) for the n-th module of modules_off: a stream each, past the fixed ones.
double module_uniform(uint64_t seed, size_t n) { return uniform(seed, Stream(kModuleOff + n)); }

double symmetric(uint64_t seed, Stream s, double half_width) { return half_width * (2 * uniform(seed, s) - 1); }
double between(uint64_t seed, Stream s, const std::array<double, 2>& r) {
  return r[0] + uniform(seed, s) * (r[1] - r[0]);
}

constexpr double kPi = 3.14159265358979323846;

/// The bounds a job or plan may state (docs/training.md lists them).
struct Limits {
  double start_xy_m = 0.5, start_yaw_deg = 180, com_offset_m = 0.05;
  std::array<double, 2> friction{0.1, 3}, mass{0.5, 2}, gain{0.25, 4};
  int latency = 10;
};
constexpr Limits kLimits{};

std::string text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

/// {"posture": 0.5, ...}: module names with the probability, in [0, 1], that a rollout runs without it.
void modules_off_from_json(const nlohmann::json& j, const std::string& field,
                           std::vector<std::pair<std::string, double>>& out,
                           std::vector<RandomisationProblem>& problems) {
  if (!j.is_object()) {
    problems.emplace_back(field, "expected an object of module names and probabilities, e.g. {\"posture\": 0.5}");
    return;
  }
  for (const auto& [name, p] : j.items()) {
    const double x = p.is_number() ? p.get<double>() : NAN;
    if (!(x >= 0 && x <= 1)) problems.emplace_back(field + "." + name, "expected a probability in [0, 1]");
    else out.emplace_back(name, x);
  }
}

}  // namespace

bool RolloutRandomisation::any() const { return !(*this == RolloutRandomisation{}); }

bool RolloutRandomisation::operator==(const RolloutRandomisation& o) const {
  return start_xy_m == o.start_xy_m && start_yaw_deg == o.start_yaw_deg && friction_scale == o.friction_scale &&
         mass_scale == o.mass_scale && com_offset_m == o.com_offset_m && servo_gain_scale == o.servo_gain_scale &&
         servo_latency_steps == o.servo_latency_steps && modules_off == o.modules_off;
}

RolloutVariation draw_variation(const RolloutRandomisation& b, uint64_t seed) {
  RolloutVariation v;
  if (!b.any()) return v;
  v.start_dx = symmetric(seed, kStartX, b.start_xy_m);
  v.start_dy = symmetric(seed, kStartY, b.start_xy_m);
  v.start_dyaw_rad = symmetric(seed, kStartYaw, b.start_yaw_deg) * kPi / 180;
  v.friction_scale = between(seed, kFriction, b.friction_scale);
  v.robot.body_mass_scale = between(seed, kMass, b.mass_scale);
  v.robot.com_offset = {symmetric(seed, kComX, b.com_offset_m), symmetric(seed, kComY, b.com_offset_m),
                        symmetric(seed, kComZ, b.com_offset_m)};
  v.robot.servo_gain_scale = between(seed, kGain, b.servo_gain_scale);
  const int lo = b.servo_latency_steps[0], span = b.servo_latency_steps[1] - lo + 1;
  v.robot.servo_latency_steps = lo + std::min(span - 1, int(uniform(seed, kLatency) * span));
  for (size_t n = 0; n < b.modules_off.size(); ++n)
    if (module_uniform(seed, n) < b.modules_off[n].second) v.modules_off.push_back(b.modules_off[n].first);
  return v;
}

Scene varied_scene(const Scene& scene, const RolloutVariation& v) {
  Scene out = scene;
  out.start_position[0] += v.start_dx;
  out.start_position[1] += v.start_dy;
  out.start_yaw += v.start_dyaw_rad;
  out.ground_friction *= v.friction_scale;
  for (SceneBox& b : out.boxes) b.friction *= v.friction_scale;
  for (SceneCylinder& c : out.cylinders) c.friction *= v.friction_scale;
  return out;
}

RolloutRandomisation randomisation_from_json(const nlohmann::json& j, const std::string& field,
                                             std::vector<RandomisationProblem>& problems) {
  RolloutRandomisation r;
  if (!j.is_object()) {
    problems.emplace_back(field, "expected an object, e.g. {\"start_yaw_deg\": 10, \"friction_scale\": [0.8, 1.2]}");
    return r;
  }
  const auto bad = [&](const std::string& key, const std::string& what) {
    problems.emplace_back(field + "." + key, what);
  };
  const auto half_width = [&](const std::string& key, double max, double& out) {
    const double x = j[key].is_number() ? j[key].get<double>() : NAN;
    if (!(x >= 0 && x <= max)) bad(key, "expected a number in [0, " + text(max) + "]");
    else out = x;
  };
  const auto range = [&](const std::string& key, const std::array<double, 2>& limits, std::array<double, 2>& out) {
    const nlohmann::json& v = j[key];
    const bool pair = v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number();
    const double lo = pair ? v[0].get<double>() : NAN, hi = pair ? v[1].get<double>() : NAN;
    if (!(lo >= limits[0] && lo <= hi && hi <= limits[1]))
      bad(key, "expected [lo, hi] with " + text(limits[0]) + " <= lo <= hi <= " + text(limits[1]));
    else out = {lo, hi};
  };
  for (const auto& [key, value] : j.items()) {
    if (key == "start_xy_m") half_width(key, kLimits.start_xy_m, r.start_xy_m);
    else if (key == "start_yaw_deg") half_width(key, kLimits.start_yaw_deg, r.start_yaw_deg);
    else if (key == "com_offset_m") half_width(key, kLimits.com_offset_m, r.com_offset_m);
    else if (key == "friction_scale") range(key, kLimits.friction, r.friction_scale);
    else if (key == "mass_scale") range(key, kLimits.mass, r.mass_scale);
    else if (key == "servo_gain_scale") range(key, kLimits.gain, r.servo_gain_scale);
    else if (key == "servo_latency_steps") {
      const bool pair = value.is_array() && value.size() == 2 && value[0].is_number_integer() &&
                        value[1].is_number_integer();
      const long long lo = pair ? value[0].get<long long>() : -1, hi = pair ? value[1].get<long long>() : -1;
      if (!(lo >= 0 && lo <= hi && hi <= kLimits.latency))
        bad(key, "expected [lo, hi], integers with 0 <= lo <= hi <= " + std::to_string(kLimits.latency));
      else r.servo_latency_steps = {int(lo), int(hi)};
    } else if (key == "modules_off") {
      modules_off_from_json(value, field + "." + key, r.modules_off, problems);
    } else {
      bad(key, "unknown key (known: start_xy_m, start_yaw_deg, friction_scale, mass_scale, com_offset_m, "
               "servo_gain_scale, servo_latency_steps, modules_off)");
    }
  }
  return r;
}

nlohmann::json to_json(const RolloutRandomisation& r) {
  const RolloutRandomisation none;
  nlohmann::json j = nlohmann::json::object();
  if (r.start_xy_m != none.start_xy_m) j["start_xy_m"] = r.start_xy_m;
  if (r.start_yaw_deg != none.start_yaw_deg) j["start_yaw_deg"] = r.start_yaw_deg;
  if (r.friction_scale != none.friction_scale) j["friction_scale"] = r.friction_scale;
  if (r.mass_scale != none.mass_scale) j["mass_scale"] = r.mass_scale;
  if (r.com_offset_m != none.com_offset_m) j["com_offset_m"] = r.com_offset_m;
  if (r.servo_gain_scale != none.servo_gain_scale) j["servo_gain_scale"] = r.servo_gain_scale;
  if (r.servo_latency_steps != none.servo_latency_steps) j["servo_latency_steps"] = r.servo_latency_steps;
  for (const auto& [name, p] : r.modules_off) j["modules_off"][name] = p;
  return j;
}

}  // namespace locomod::sim
