#include "sim/robot_init.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "core/controller.h"
#include "sim/robot_init_clamps.h"
#include "sim/robot_model.h"
#include "sim/stance.h"
#include "sim/urdf_model.h"
#include "core/printf_text.h"

namespace locomod::sim {
namespace {

constexpr double kDeg = M_PI / 180;

// MORF's neutral stance (CF 125 deg, FT -14 deg in the controller convention): insect-style legs
// mapped onto that convention stand in it.
const std::vector<double> kMorfStance = {0, 0.35, -0.04};

// Servo rule, from MORF's XM430s: the loaded speed is 0.375 of the URDF's no-load velocity (1.8 of
// 4.8 rad/s); kp reaches the stall torque at 1/15 rad (60 N m/rad for 4 N m); kd keeps MORF's
// damping ratio, kd = 0.3 sqrt(kp / 60 * I / I_morf) with I a leg's inertia about its hip in the
// stance; the armature grows with the servo, 0.005 kg m^2 per 4 N m.
constexpr double kSpeedOfVelocity = 0.375;
constexpr double kKpPerTorque = 15;
constexpr double kMorfKp = 60, kMorfKd = 0.3;
constexpr double kMorfLegInertia = 2.56e-3;  // kg m^2: robot init's measure of robots/morf.urdf
constexpr double kArmaturePerTorque = 0.005 / 4;
// Without URDF effort limits, the torque scales with the mass the legs hold times their reach,
// from MORF's 4 N m for its 4.2 kg, feet 0.198 m from the hips in the stance.
constexpr double kTorquePerKgM = 4.0 / (4.2 * 0.198);

// A mammal-style leg's stance: the foot under its first flexing joint at this fraction of the
// flexing part's stretched length.
constexpr double kStandOfLeg = 0.8;

// `v` to `decimals` places, written as the shortest decimal ("5.1", not "5.1000000000000005").
double rounded(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(v * scale) / scale;
  return r == 0 ? 0.0 : r;  // no "-0"
}

// A clamp (rad) as the file's [lo, hi] deg, rounded inward to 0.1 deg so that it stays inside the
// range it was drawn from; an unbounded end (a continuous joint) is +-180 deg.
nlohmann::ordered_json clamp_deg(const std::array<double, 2>& c) {
  const double lo = std::isfinite(c[0]) ? std::ceil(c[0] / kDeg * 10 - 1e-6) / 10 : -180.0;
  const double hi = std::isfinite(c[1]) ? std::floor(c[1] / kDeg * 10 + 1e-6) / 10 : 180.0;
  return {rounded(lo, 1), rounded(hi, 1)};
}

// The angle about unit axis `a` that turns `v` closest to the direction `d`.
double angle_towards(const Eigen::Vector3d& a, const Eigen::Vector3d& v, const Eigen::Vector3d& d) {
  const Eigen::Vector3d perp = v - v.dot(a) * a;
  return std::atan2(a.cross(perp).dot(d), perp.dot(d));
}

enum class Rule { Yaw, Lift, Lower, Swing };

struct Leg {
  std::vector<int> chain;  // revolute links from the body out
  int foot = -1, tip = -1;  // the foot link and its shape farthest from the last joint
  Eigen::Vector3d hip, outward;
  int side = 1;
  int position = LOCOMOD_LEG_MIDDLE;
  std::string name;
  std::vector<double> sign, zero;  // per group; zero in rad
  std::vector<Rule> rule;
  double phase = 0;
};

struct Drafter {
  Drafter(const UrdfModel& model, RobotDraft& draft) : urdf(model), d(draft) {}
  const UrdfModel& urdf;
  RobotDraft& d;
  std::vector<Leg> legs;
  bool insect = false;
  std::vector<std::string> groups;
  std::vector<double> stance;

  void note(const std::string& s) { d.notes.push_back(s); }
  Eigen::Vector3d axis(const std::vector<Eigen::Isometry3d>& poses, int link) const {
    return poses[link].linear() * urdf.links[link].axis;
  }
  Eigen::Vector3d tip_point(const std::vector<Eigen::Isometry3d>& poses, const Leg& l) const {
    return (poses[l.foot] * urdf.links[l.foot].shapes[l.tip].origin).translation();
  }
  const std::string& joint(int link) const { return urdf.links[link].joint; }

  // Legs are the chains of revolute joints from the root to the end links, those with the
  // largest number of joints that at least two chains share (a head or a tail on one joint is
  // not a leg).
  void find_legs(const std::vector<Eigen::Isometry3d>& rest) {
    const size_t n = urdf.links.size();
    std::vector<int> children(n, 0);
    for (size_t i = 1; i < n; ++i) ++children[urdf.links[i].parent];
    std::map<int, Leg> by_end;  // the last revolute link -> its leg
    for (size_t i = 1; i < n; ++i) {
      if (children[i] > 0) continue;
      Leg l;
      for (int k = static_cast<int>(i); k > 0; k = urdf.links[k].parent)
        if (urdf.links[k].revolute) l.chain.insert(l.chain.begin(), k);
      if (l.chain.empty()) continue;
      Leg& leg = by_end.emplace(l.chain.back(), l).first->second;
      // The foot: the link at the chain's end (or fixed below it) whose shape reaches farthest.
      for (int k = static_cast<int>(i);; k = urdf.links[k].parent) {
        const Eigen::Vector3d from = rest[l.chain.back()].translation();
        for (size_t s = 0; s < urdf.links[k].shapes.size(); ++s) {
          const double reach = ((rest[k] * urdf.links[k].shapes[s].origin).translation() - from).norm();
          if (leg.foot < 0 || reach > ((rest[leg.foot] * urdf.links[leg.foot].shapes[leg.tip].origin).translation() - from).norm())
            leg.foot = k, leg.tip = static_cast<int>(s);
        }
        if (k == l.chain.back()) break;
      }
    }
    std::map<size_t, int> count;
    for (const auto& [end, l] : by_end)
      if (l.chain.size() >= 2 && l.foot >= 0) ++count[l.chain.size()];
    size_t joints = 0;
    for (const auto& [size, c] : count)
      if (c >= 2) joints = size;
    if (joints == 0)
      throw std::runtime_error(urdf.path + ": no legs found: a leg is a chain of at least two revolute joints from the "
                               "root to an end link with a collision shape, and at least two chains must match");
    for (const auto& [end, l] : by_end) {
      if (l.chain.size() == joints && l.foot >= 0)
        legs.push_back(l);
      else
        note("not a leg: the chain to '" + urdf.links[end].name + "' (" + std::to_string(l.chain.size()) +
             " joint(s)" + (l.foot < 0 ? ", no collision shape at its end" : "") + ")");
    }
    note(std::to_string(legs.size()) + " legs of " + std::to_string(joints) +
         " revolute joints: the chains from the root to an end link with that many joints");
  }

  // Side by the sign of the hip's y in the root frame, position by its x within the hips' span.
  void tag_legs(const std::vector<Eigen::Isometry3d>& rest) {
    double lo = 1e300, hi = -1e300;
    for (Leg& l : legs) {
      l.hip = rest[l.chain.front()].translation();
      lo = std::min(lo, l.hip.x()), hi = std::max(hi, l.hip.x());
    }
    for (Leg& l : legs) {
      // A hip on the midline: the side the foot is on.
      const double y = std::abs(l.hip.y()) >= 1e-3 ? l.hip.y() : tip_point(rest, l).y();
      if (std::abs(y) < 1e-3)
        throw std::runtime_error(urdf.path + ": joint '" + joint(l.chain.front()) + "' and its foot are on the body's " +
                                 "midline (y = 0): a leg must be on the left (+y) or the right (-y)");
      l.side = y > 0 ? 1 : -1;
      const double t = hi - lo < 1e-6 ? 0 : (l.hip.x() - 0.5 * (lo + hi)) / (0.5 * (hi - lo));
      l.position = t > 1.0 / 3 ? LOCOMOD_LEG_FRONT : t < -1.0 / 3 ? LOCOMOD_LEG_HIND : LOCOMOD_LEG_MIDDLE;
      // Outward: along the first link when it leaves the body sideways, else straight to the side.
      const Eigen::Vector3d first = rest[l.chain[1]].translation() - l.hip;
      l.outward = Eigen::Vector3d(first.x(), first.y(), 0);
      if (l.outward.norm() < 1e-6 || std::abs(l.outward.normalized().y()) < 0.34) l.outward = Eigen::Vector3d(0, l.side, 0);
      l.outward.normalize();
    }
    // Controller order: the left legs front to hind, then the right legs.
    std::stable_sort(legs.begin(), legs.end(), [](const Leg& a, const Leg& b) {
      return a.side != b.side ? a.side > b.side : a.hip.x() > b.hip.x();
    });
    std::map<std::string, int> used;
    for (Leg& l : legs) {
      const std::string base = std::string(position_name(l.position)) + (l.side > 0 ? "_left" : "_right");
      l.name = base + (used[base]++ ? "_" + std::to_string(used[base]) : "");
      note(l.name + ": hip joint '" + joint(l.chain.front()) + printf_text("' at x %+.3f, y %+.3f m", l.hip.x(), l.hip.y()) +
           " (left is +y, or the foot's y for a hip on the midline; front, middle, hind by thirds of the hips' x span), "
           "foot link '" + urdf.links[l.foot].name + "'");
    }
  }

  // Signs by MORF's convention: a hip yaw (vertical axis) moves the foot backwards, the next joint
  // lifts the leg, the ones after it lower the foot. A leg whose first joint is not a yaw is
  // mammal-style: each joint either lifts the leg outward (abduction) or swings the foot backwards.
  void map_joints(const std::vector<Eigen::Isometry3d>& rest) {
    insect = std::all_of(legs.begin(), legs.end(),
                         [&](const Leg& l) { return std::abs(axis(rest, l.chain.front()).z()) > 0.7; });
    const size_t n = legs[0].chain.size();
    const std::vector<std::string> names = insect ? std::vector<std::string>{"BC", "CF", "FT"}
                                                  : std::vector<std::string>{"HAA", "HFE", "KFE"};
    for (size_t g = 0; g < n; ++g) groups.push_back(n == 3 ? names[g] : "J" + std::to_string(g + 1));
    note(std::string(insect ? "insect-style legs (the first joint turns about the vertical): groups "
                            : "mammal-style legs (the first joint does not turn about the vertical): groups ") +
         [&] { std::string s; for (auto& g : groups) s += (s.empty() ? "" : ", ") + g; return s; }() +
         ", from the body out");
    for (Leg& l : legs) {
      for (size_t g = 0; g < n; ++g) {
        const Eigen::Vector3d a = axis(rest, l.chain[g]);
        const double lift = a.cross(l.outward).z(), swing = a.cross(Eigen::Vector3d::UnitZ()).x();
        Rule rule;
        double value;
        if (insect)
          rule = g == 0 ? Rule::Yaw : g == 1 ? Rule::Lift : Rule::Lower;
        else
          rule = std::abs(lift) >= std::abs(swing) ? Rule::Lift : Rule::Swing;
        switch (rule) {
          case Rule::Yaw: value = l.side * a.z(); break;
          case Rule::Lift: value = lift; break;
          case Rule::Lower: value = -lift; break;
          default: value = swing;
        }
        l.rule.push_back(rule);
        l.sign.push_back(value < 0 ? -1 : 1);
        if (std::abs(value) < 0.3)
          d.confirm.push_back(l.name + " joint '" + joint(l.chain[g]) + "': its axis is nearly square to the motion " +
                              "its group stands for; check the sign by moving it");
      }
      l.zero.assign(n, 0.0);
      if (!insect || n < 3) continue;
      // Zeros: CF 0 with the femur hanging straight down, FT 0 with the tibia pointing in
      // toward the body (MORF's zeros); the yaw keeps the URDF's mounting angle.
      const Eigen::Vector3d femur = rest[l.chain[2]].translation() - rest[l.chain[1]].translation();
      l.zero[1] = rounded(angle_towards(axis(rest, l.chain[1]), femur, -Eigen::Vector3d::UnitZ()) / kDeg, 1) * kDeg;
      std::vector<double> q(urdf.links.size(), 0.0);
      q[l.chain[1]] = l.zero[1];
      const std::vector<Eigen::Isometry3d> bent = link_poses(urdf, q);
      const Eigen::Vector3d tibia = tip_point(bent, l) - bent[l.chain[2]].translation();
      l.zero[2] = rounded(angle_towards(axis(bent, l.chain[2]), tibia, -l.outward) / kDeg, 1) * kDeg;
    }
    const char* const rules[] = {"positive moves the foot backwards",
                                 insect ? "positive lifts the leg" : "positive moves the foot outward (an abduction)",
                                 "positive lowers the foot", "positive swings the foot backwards"};
    for (size_t g = 0; g < n; ++g) {
      std::string line = groups[g] + ": " + rules[int(legs[0].rule[g])] + "; signs";
      for (const Leg& l : legs) line += printf_text(" %+.0f", l.sign[g]);
      line += insect ? printf_text(", zeros %.1f deg (", legs[0].zero[g] / kDeg) : std::string(", zeros 0 (the URDF's rest pose");
      if (insect) line += g == 0 ? "the URDF's mounting angle" : g == 1 ? "femur hanging straight down" : "tibia square to the femur, pointing in";
      note(line + ")");
    }
  }

  double joint_q(const Leg& l, size_t g, double controller) const { return l.sign[g] * controller + l.zero[g]; }

  // Each leg's length from its first swinging joint (group `first_swing`) to its tip, at rest.
  std::vector<double> swing_reach(const std::vector<Eigen::Isometry3d>& rest, size_t first_swing) const {
    std::vector<double> reach(legs.size(), 0.0);
    for (size_t i = 0; i < legs.size(); ++i) {
      const Leg& l = legs[i];
      for (size_t k = first_swing + 1; k < groups.size(); ++k)
        reach[i] += (rest[l.chain[k]].translation() - rest[l.chain[k - 1]].translation()).norm();
      reach[i] += (tip_point(rest, l) - rest[l.chain.back()].translation()).norm();
    }
    return reach;
  }

  // How far the stance of controller angles `c` puts the feet from under their hips at
  // kStandOfLeg of `reach`; empty when a joint would leave the URDF's limits.
  std::optional<double> stance_cost(const std::vector<double>& c, const std::vector<size_t>& swing,
                                    const std::vector<double>& reach) const {
    std::vector<double> q(urdf.links.size(), 0.0);
    for (const Leg& l : legs)
      for (size_t g = 0; g < groups.size(); ++g) {
        q[l.chain[g]] = joint_q(l, g, c[g]);
        const auto& lim = urdf.links[l.chain[g]].limit;
        if (!(q[l.chain[g]] >= lim[0] && q[l.chain[g]] <= lim[1])) return std::nullopt;
      }
    const std::vector<Eigen::Isometry3d> poses = link_poses(urdf, q);
    double cost = 0;
    for (size_t i = 0; i < legs.size(); ++i) {
      const Eigen::Vector3d hip = poses[legs[i].chain[swing[0]]].translation(), foot = tip_point(poses, legs[i]);
      cost += std::pow(foot.x() - hip.x(), 2) + std::pow(foot.z() - (hip.z() - kStandOfLeg * reach[i]), 2);
    }
    for (size_t g : swing) cost += 1e-6 * c[g] * c[g];  // of equal stances, the least bent
    return cost;
  }

  // Mammal-style legs stand with each foot under its first swinging joint at kStandOfLeg of the
  // swinging part's length: a grid search over the swinging groups' angles inside the clamps.
  void find_stance(const std::vector<Eigen::Isometry3d>& rest) {
    const size_t n = groups.size();
    stance.assign(n, 0.0);
    if (insect && n == 3) {
      stance = kMorfStance;
      note("stance_weights [0, 0.35, -0.04]: MORF's stance (CF 125 deg, FT -14 deg), which the zeros above map onto");
      return;
    }
    std::vector<size_t> swing;
    for (size_t g = 0; g < n; ++g)
      if (legs[0].rule[g] == Rule::Swing || legs[0].rule[g] == Rule::Lower) swing.push_back(g);
    if (swing.empty() || swing.size() > 3) {
      note("stance_weights all 0: the rest pose (no swinging joints to stand on)");
      return;
    }
    const std::vector<double> reach = swing_reach(rest, swing[0]);
    const double step = (swing.size() == 3 ? 6 : 2) * kDeg;
    const int steps = static_cast<int>(std::round(2 * 150 * kDeg / step));
    std::vector<double> c(n, 0.0), best_c;
    double best = 1e300;
    std::vector<int> at(swing.size(), 0);
    for (;;) {
      for (size_t s = 0; s < swing.size(); ++s) c[swing[s]] = -150 * kDeg + at[s] * step;
      const std::optional<double> cost = stance_cost(c, swing, reach);
      if (cost && *cost < best) best = *cost, best_c = c;
      size_t s = 0;
      while (s < at.size() && ++at[s] > steps) at[s++] = 0;
      if (s == at.size()) break;
    }
    if (best_c.empty()) {
      note("stance_weights all 0: no stance with the feet under the hips fits inside the URDF's limits");
      return;
    }
    for (size_t g = 0; g < n; ++g) stance[g] = rounded(best_c[g] / mean_kernel_sum(), 3);
    std::string angles;
    for (size_t g : swing) angles += (angles.empty() ? "" : ", ") + groups[g] + printf_text(" %.0f deg", best_c[g] / kDeg);
    note("stance_weights: each foot under its hip at " + printf_text("%.0f%%", 100 * kStandOfLeg) +
         " of the leg's length (" + angles + ", by a grid search inside the URDF's limits); the others 0");
  }

  // Alternating (a tripod on six legs, a trot on four) when the sides have as many legs, each
  // side's legs alternating front to hind and the sides opposite; a wave otherwise.
  std::string gait() {
    const long left = std::count_if(legs.begin(), legs.end(), [](const Leg& l) { return l.side > 0; });
    const long n = static_cast<long>(legs.size());
    if (2 * left == n) {
      for (long i = 0; i < n; ++i) legs[i].phase = 0.5 * ((i % left + (i >= left ? 1 : 0)) % 2);
      const std::string name = n == 6 ? "tripod" : n == 4 ? "trot" : "alternating";
      note("gait " + name + ": each side's legs alternate front to hind, the two sides opposite");
      return name;
    }
    // Wave: one leg at a time, each side hind to front, the left side first.
    for (long i = 0; i < n; ++i) {
      const long start = legs[i].side > 0 ? 0 : left, size = legs[i].side > 0 ? left : n - left;
      legs[i].phase = double(start + size - 1 - (i - start)) / n;
    }
    note("gait wave: one leg at a time, each side hind to front, the left side first (the sides have unequal legs)");
    return "wave";
  }

  nlohmann::ordered_json servo(const std::vector<Eigen::Isometry3d>& stance_poses) {
    double effort = 1e300, velocity = 1e300, mass = 0, inertia = 0, length = 0;
    for (const UrdfLink& link : urdf.links) mass += link.mass;
    for (const Leg& l : legs) {
      for (int k : l.chain) {
        effort = std::min(effort, urdf.links[k].effort > 0 ? urdf.links[k].effort : 1e300);
        velocity = std::min(velocity, urdf.links[k].velocity > 0 ? urdf.links[k].velocity : 1e300);
      }
      const Eigen::Vector3d hip = stance_poses[l.chain.front()].translation();
      for (size_t k = l.chain.front(); k < urdf.links.size(); ++k) {
        int up = static_cast<int>(k);
        while (up > l.chain.front()) up = urdf.links[up].parent;
        if (up != l.chain.front()) continue;  // not below this leg's hip
        const Eigen::Vector3d com = (stance_poses[k] * urdf.links[k].com).translation();
        inertia += urdf.links[k].mass * (com - hip).squaredNorm() / legs.size();
      }
      length += (tip_point(stance_poses, l) - hip).norm() / legs.size();
    }
    const bool rated = effort < 1e300;
    const double torque = rated ? effort : kTorquePerKgM * mass * length;
    const double speed = velocity < 1e300 ? kSpeedOfVelocity * velocity : 1.8;
    const double kp = kKpPerTorque * torque;
    const double kd = kMorfKd * std::sqrt(kp / kMorfKp * inertia / kMorfLegInertia);
    note(printf_text("servo: %.2f N m (", torque) +
         (rated ? std::string("the URDF's smallest joint effort") : std::string("scaled from MORF by mass x leg")) +
         printf_text("; %.2f kg, %.3f m hip to foot in the stance", mass, length) +
         printf_text("), %.2f rad/s (0.375 of the URDF's velocity, MORF's loaded ratio), kp %.1f = 15 x torque, ", speed, kp) +
         printf_text("kd %.3f for MORF's damping ratio with a leg inertia of %.2e kg m^2 about its hip", kd, inertia));
    d.confirm.push_back("servo: the real servos' stall torque, loaded speed and gains (the URDF's limits are often placeholders)");
    return {{"max_torque_nm", rounded(torque, 2)},   {"max_speed_rad_s", rounded(speed, 2)},
            {"kp_nm_per_rad", rounded(kp, 1)},       {"kd_nm_s_per_rad", rounded(kd, 3)},
            {"armature_kg_m2", rounded(kArmaturePerTorque * torque, 4)}};
  }
};

}  // namespace

namespace {

// Each leg's joints (sign, zero, clamp inside the URDF's limits), tags and foot.
nlohmann::ordered_json legs_json(const Drafter& dr, const UrdfModel& urdf) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Leg& l : dr.legs) {
    nlohmann::ordered_json joints = nlohmann::ordered_json::array();
    for (size_t g = 0; g < l.chain.size(); ++g) {
      const UrdfLink& link = urdf.links[l.chain[g]];
      joints.push_back({{"urdf", link.joint}, {"sign", static_cast<int>(l.sign[g])}, {"zero_deg", rounded(l.zero[g] / kDeg, 1)},
                        {"clamp_deg", clamp_deg(link.limit)}});
    }
    nlohmann::ordered_json foot = {{"link", urdf.links[l.foot].name}};
    const std::string& shape = urdf.links[l.foot].shapes[l.tip].name;
    if (!shape.empty()) foot["collision"] = shape;
    out.push_back({{"name", l.name}, {"side", l.side > 0 ? "left" : "right"}, {"position", position_name(l.position)},
                   {"joints", joints}, {"foot", foot}});
  }
  return out;
}

// The IMU and the optic sensor on the body (the optic ray's angle is set by init_robot).
nlohmann::ordered_json sensors_json(const UrdfModel& urdf, const std::vector<Eigen::Isometry3d>& rest, RobotDraft& d) {
  // The optic sensor sits at the front of the body; init_robot aims it once the stance is measured.
  // Both sensors go on the body: the heaviest of the root and the links fixed to it (a root such
  // as base_footprint lies on the ground, far from where an IMU sits).
  double head = -1e300;
  int body = 0;
  for (size_t i = 0; i < urdf.links.size(); ++i) {
    bool fixed = true;
    for (int k = static_cast<int>(i); k > 0 && fixed; k = urdf.links[k].parent) fixed = !urdf.links[k].revolute;
    if (!fixed) continue;
    if (urdf.links[i].mass > urdf.links[body].mass) body = static_cast<int>(i);
    for (const UrdfShape& s : urdf.links[i].shapes)
      head = std::max(head, farthest_point(s, rest[i] * s.origin, Eigen::Vector3d::UnitX()).x());
  }
  const Eigen::Vector3d centre = rest[body].translation();
  if (head < -1e299) head = centre.x();
  const Eigen::Vector3d optic = rest[body].inverse() * Eigen::Vector3d(head, centre.y(), centre.z());
  const std::string& body_name = urdf.links[body].name;
  d.notes.push_back("sensors: the IMU at the origin of '" + body_name +
                    "' (the heaviest link of the body), the optic sensor at the front of the body's shapes " +
                    printf_text("(x %.3f m)", head));
  d.confirm.push_back("sensors: where the real IMU and distance sensor are mounted");
  return {{"imu", {{"link", body_name}, {"xyz", {0, 0, 0}}}},
          {"optic",
           {{"link", body_name},
            {"xyz", {rounded(optic.x(), 3), rounded(optic.y(), 3), rounded(optic.z(), 3)}},
            {"forward_of_down_deg", 30}}}};
}

}  // namespace

RobotDraft draft_robot(const std::string& urdf_path, const std::string& out_path) {
  const UrdfModel urdf = read_urdf(urdf_path);
  RobotDraft d;
  Drafter dr(urdf, d);
  const std::vector<Eigen::Isometry3d> rest = link_poses(urdf, std::vector<double>(urdf.links.size(), 0.0));
  dr.find_legs(rest);
  dr.tag_legs(rest);
  dr.map_joints(rest);
  dr.find_stance(rest);
  const std::string gait = dr.gait();
  std::vector<double> q(urdf.links.size(), 0.0);
  for (const Leg& l : dr.legs)
    for (size_t g = 0; g < l.chain.size(); ++g) q[l.chain[g]] = dr.joint_q(l, g, mean_kernel_sum() * dr.stance[g]);
  const std::vector<Eigen::Isometry3d> stance = link_poses(urdf, q);

  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(out_path).parent_path();
  nlohmann::ordered_json& f = d.file;
  f["format"] = "locomod.robot";
  f["version"] = 2;
  f["name"] = fs::path(urdf_path).stem().string();
  f["description"] = "Drafted by locomod robot init from " + fs::path(urdf_path).filename().string() + "; confirm before use.";
  f["urdf"] = fs::relative(fs::absolute(urdf_path), folder).generic_string();
  f["base_link"] = urdf.links[0].name;
  f["joint_groups"] = dr.groups;
  std::vector<double> phases;
  for (const Leg& l : dr.legs) phases.push_back(l.phase);
  f["gait"] = {{"name", gait}, {"phases", phases}};
  f["stance_weights"] = dr.stance;
  f["legs"] = legs_json(dr, urdf);
  f["servo"] = dr.servo(stance);
  f["sensors"] = sensors_json(urdf, rest, d);
  const PhysicsConfig p;
  f["physics"] = {{"rate_hz", p.rate_hz},         {"controller_rate_hz", p.controller_rate_hz},
                  {"solver_iterations", p.solver_iterations}, {"friction", p.friction},
                  {"link_damping", p.link_damping}, {"erp2", p.erp2},
                  {"linear_slop", p.linear_slop},   {"least_squares_residual", p.least_squares_residual}};
  d.notes.push_back("physics: MORF's settings (240 Hz physics, 60 Hz control)");
  return d;
}

RobotDraft init_robot(const std::string& urdf_path, const std::string& out_path) {
  RobotDraft d = draft_robot(urdf_path, out_path);
  const auto save = [&] {
    std::ofstream out(out_path);
    out << d.file.dump(2) << "\n";
    if (!out) throw std::runtime_error(out_path + ": cannot write");
  };
  save();
  const RobotModel m = load_robot_model(out_path);
  // The draft's clamps are the URDF's limits; the kinematic rule narrows them around the stance.
  const KinematicClamps clamps = kinematic_clamps(m);
  const size_t groups = m.config.joint_groups.size();
  for (int j = 0; j < m.joint_count(); ++j)
    d.file["legs"][j / groups]["joints"][j % groups]["clamp_deg"] = clamp_deg(clamps.clamp[j]);
  d.notes.push_back("clamps: the range around the stance in which the body stays clear of the ground and the feet do not "
                    "fold in under the legs, inside the URDF's limits:");
  for (const std::string& n : clamps.notes) d.notes.push_back("  " + n);
  d.confirm.push_back("clamp_deg: the real servos' limits, which may be narrower still");
  // The optic ray meets the ground a quarter of a leg ahead of the front feet (or of the head, if
  // that is farther) with the body at the walking height.
  double front = m.head_x;
  for (const Eigen::Vector3d& foot : m.stance.feet) front = std::max(front, foot.x());
  const Eigen::Vector3d mount = link_poses(m.urdf, std::vector<double>(m.urdf.links.size(), 0.0))[m.optic_link] *
                                Eigen::Vector3d(m.config.optic.mount.xyz.data());
  const double ahead = front + 0.25 * m.layout.leg_length_m - mount.x();
  const double angle = std::clamp(std::atan2(ahead, m.layout.walk_height_m) / kDeg, 20.0, 70.0);
  d.file["sensors"]["optic"]["forward_of_down_deg"] = rounded(angle, 0);
  d.notes.push_back(printf_text("optic ray %.0f deg forward of down: it meets the ground %.3f m ahead of the front feet with "
                        "the body at the walking height %.3f m",
                        rounded(angle, 0), 0.25 * m.layout.leg_length_m, m.layout.walk_height_m));
  save();
  return d;
}

}  // namespace locomod::sim
