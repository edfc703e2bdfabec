#include "sim/robot_mapping_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/controller.h"
#include "sim/stance.h"
#include "core/printf_text.h"

namespace locomod::sim {
namespace {

std::string leg_field(int leg) { return "legs[" + std::to_string(leg) + "]"; }
std::string joint_field(int leg, int group) { return leg_field(leg) + ".joints[" + std::to_string(group) + "]"; }

bool is_ancestor(const UrdfModel& urdf, int ancestor, int link) {
  for (; link >= 0; link = urdf.links[link].parent)
    if (link == ancestor) return true;
  return false;
}

struct Checker {
  explicit Checker(const RobotModel& robot) : r(robot), groups(robot.layout.joints_per_leg()) {}
  const RobotModel& r;
  int groups;
  std::vector<MappingFinding> found;

  void error(const std::string& field, const std::string& what) { found.push_back({true, field, what}); }
  void warning(const std::string& field, const std::string& what) { found.push_back({false, field, what}); }
  const std::string& joint_name(int leg, int group) const { return r.config.legs[leg].joints[group].urdf; }
  int group_of(int leg, int link) const {
    for (int g = 0; g < groups; ++g)
      if (r.joint_link[leg * groups + g] == link) return g;
    return -1;
  }

  // The group order along each leg's chain must be one chain and the same on every leg: a leg
  // listing two joints the other way round gets the other legs' weights on the wrong joints.
  bool chains() {
    std::vector<std::vector<int>> orders(r.leg_count());
    bool ok = true;
    for (int leg = 0; leg < r.leg_count(); ++leg) {
      const std::vector<int> chain = r.leg_chain(leg);
      for (size_t i = 1; i < chain.size(); ++i)
        if (!is_ancestor(r.urdf, chain[i - 1], chain[i])) {
          error(joint_field(leg, group_of(leg, chain[i])) + ".urdf",
                "joint '" + r.urdf.links[chain[i]].joint + "' is not on the chain of joint '" +
                    r.urdf.links[chain[i - 1]].joint + "': a leg's joints must be one chain from the body");
          ok = false;
        }
      for (int link : chain) orders[leg].push_back(group_of(leg, link));
      const int foot = r.foot_link[leg];
      if (!is_ancestor(r.urdf, chain.back(), foot)) {
        std::string owner;
        for (int other = 0; other < r.leg_count(); ++other)
          if (other != leg && is_ancestor(r.urdf, r.leg_chain(other).back(), foot))
            owner = " (it is on " + leg_field(other) + " '" + r.config.legs[other].name + "')";
        error(leg_field(leg) + ".foot.link", "link '" + r.urdf.links[foot].name + "' is not at the end of this leg's chain, below joint '" +
                                                 r.urdf.links[chain.back()].joint + "'" + owner);
        ok = false;
      }
    }
    // The order most legs share is the robot's; a leg that differs has joints swapped.
    const std::vector<int>* common = &orders[0];
    for (const auto& o : orders)
      if (std::count(orders.begin(), orders.end(), o) > std::count(orders.begin(), orders.end(), *common)) common = &o;
    const auto names = [&](const std::vector<int>& order) {
      std::string s;
      for (int g : order) s += (s.empty() ? "" : ", ") + (g < 0 ? std::string("?") : r.config.joint_groups[g]);
      return s;
    };
    for (int leg = 0; leg < r.leg_count(); ++leg)
      if (orders[leg] != *common) {
        error(leg_field(leg) + ".joints", "from the body out its joints are groups " + names(orders[leg]) +
                                              " where the other legs' are " + names(*common) + ": two joints swapped?");
        ok = false;
      }
    return ok;
  }

  // Left and right by the sign of y of the hip in the body frame; front, middle and hind by its x
  // within the span of the hips.
  void tags(const std::vector<Eigen::Isometry3d>& poses) {
    double lo = 1e300, hi = -1e300;
    std::vector<Eigen::Vector3d> hips;
    for (int leg = 0; leg < r.leg_count(); ++leg) {
      hips.push_back(poses[r.leg_chain(leg).front()].translation());
      lo = std::min(lo, hips.back().x());
      hi = std::max(hi, hips.back().x());
    }
    const double centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    for (int leg = 0; leg < r.leg_count(); ++leg) {
      const LegConfig& l = r.config.legs[leg];
      // A hip on the midline: the side its foot stands on.
      const bool midline = std::abs(hips[leg].y()) < 1e-3;
      const double y = midline ? r.stance.feet[leg].y() : hips[leg].y();
      const std::string at = printf_text("its hip is at x %+.3f, y %+.3f m", hips[leg].x(), hips[leg].y()) +
                             (midline ? printf_text(" and its foot at y %+.3f m", y) : "");
      if (std::abs(y) < 1e-3)
        warning(leg_field(leg) + ".side", "tagged " + std::string(l.side > 0 ? "left" : "right") + " but " + at +
                                              ", on the midline");
      else if ((y > 0) != (l.side > 0))
        error(leg_field(leg) + ".side", "tagged " + std::string(l.side > 0 ? "left" : "right") + " but " + at +
                                            " (left is +y in the body frame)");
      if (half < 1e-6) continue;
      const double t = (hips[leg].x() - centre) / half;  // -1 hindmost hip, +1 foremost
      const bool wrong = (l.position == LOCOMOD_LEG_FRONT && t < 0) || (l.position == LOCOMOD_LEG_HIND && t > 0) ||
                         (l.position == LOCOMOD_LEG_MIDDLE && std::abs(t) > 2.0 / 3);
      const bool doubtful = (l.position == LOCOMOD_LEG_FRONT && t < 1.0 / 3) ||
                            (l.position == LOCOMOD_LEG_HIND && t > -1.0 / 3) ||
                            (l.position == LOCOMOD_LEG_MIDDLE && std::abs(t) > 1.0 / 3);
      const std::string what = "tagged " + std::string(position_name(l.position)) + " but " + at +
                               printf_text(", %.0f%% of the way from the hindmost hip to the foremost", 50 * (t + 1));
      if (wrong)
        error(leg_field(leg) + ".position", what);
      else if (doubtful)
        warning(leg_field(leg) + ".position", what);
    }
  }

  // The same weight must move mirrored legs alike: a joint's signed axis, mirrored through the
  // body's x-z plane, must be its mirror joint's. Legs are mirrors when one's hip is the other's
  // mirrored.
  void mirrors(const std::vector<Eigen::Isometry3d>& zero_poses) {
    const auto hip = [&](int leg) { return zero_poses[r.leg_chain(leg).front()].translation(); };
    const Eigen::Vector3d mirror(1, -1, 1);
    for (int left = 0; left < r.leg_count(); ++left) {
      if (r.config.legs[left].side < 0) continue;
      int right = -1;
      double best = 0.1 * r.layout.leg_length_m;
      for (int other = 0; other < r.leg_count(); ++other) {
        const double d = (hip(left) - hip(other).cwiseProduct(mirror)).norm();
        if (r.config.legs[other].side < 0 && d < best) best = d, right = other;
      }
      if (right < 0) continue;
      for (int g = 0; g < groups; ++g) {
        const auto signed_axis = [&](int leg) {
          const int link = r.joint_link[leg * groups + g];
          return Eigen::Vector3d(r.joint_sign[leg * groups + g] * (zero_poses[link].linear() * r.urdf.links[link].axis));
        };
        // A rotation axis is a pseudovector: its mirror image through x-z is (-x, y, -z).
        const Eigen::Vector3d mirrored = -signed_axis(right).cwiseProduct(mirror);
        const double agree = signed_axis(left).dot(mirrored);
        if (agree < -0.5)
          error(joint_field(right, g) + ".sign",
                "joint '" + joint_name(right, g) + "' turns the opposite way to its mirror joint '" + joint_name(left, g) +
                    "' of " + leg_field(left) + " '" + r.config.legs[left].name +
                    "' for the same controller angle: one of their signs is wrong");
      }
    }
  }

  void clamps() {
    const double gain = mean_kernel_sum();
    for (int leg = 0; leg < r.leg_count(); ++leg)
      for (int g = 0; g < groups; ++g) {
        const int j = leg * groups + g;
        const UrdfLink& link = r.urdf.links[r.joint_link[j]];
        const auto& c = r.joint_clamp[j];
        const std::string deg = printf_text("[%.1f, %.1f] deg", c[0] * 180 / M_PI, c[1] * 180 / M_PI);
        if (c[0] < link.limit[0] - 1e-6 || c[1] > link.limit[1] + 1e-6)
          warning(joint_field(leg, g) + ".clamp_deg",
                  deg + " reaches beyond joint '" + link.joint + "''s URDF limits " +
                      printf_text("[%.1f, %.1f] deg", link.limit[0] * 180 / M_PI, link.limit[1] * 180 / M_PI));
        const double q = r.joint_sign[j] * gain * r.config.stance[g] + r.joint_zero[j];
        if (q < c[0] - 1e-9 || q > c[1] + 1e-9)
          warning("stance_weights[" + std::to_string(g) + "]",
                  "puts joint '" + link.joint + printf_text("' at %.1f deg, beyond its clamp ", q * 180 / M_PI) + deg + " (" +
                      joint_field(leg, g) + ".clamp_deg): it stands clamped");
      }
  }

  void stance(const std::vector<Eigen::Isometry3d>& poses) {
    const double leg_length = r.layout.leg_length_m;
    double ground = 1e300;
    for (const Eigen::Vector3d& f : r.stance.feet) ground = std::min(ground, f.z());
    for (int leg = 0; leg < r.leg_count(); ++leg) {
      const double above = r.stance.feet[leg].z() - ground;
      if (above > kFootOffGroundOfLeg * leg_length)
        warning(leg_field(leg) + ".foot",
                printf_text("the foot is %.3f m above the lowest foot in the stance (%.0f%% of the leg length): it does not "
                       "reach the ground",
                       above, 100 * above / leg_length));
    }
    double belly = 1e300;
    std::string lowest_other;
    double lowest_other_z = 1e300;
    std::vector<bool> body(r.urdf.links.size(), false);
    std::vector<bool> foot(r.urdf.links.size(), false);
    for (int f : r.foot_link) foot[f] = true;
    for (size_t i = 0; i < r.urdf.links.size(); ++i) {
      const UrdfLink& link = r.urdf.links[i];
      body[i] = i == 0 || (!link.revolute && body[link.parent]);
      for (const UrdfShape& s : link.shapes) {
        const double z = lowest_point(s, poses[i] * s.origin).z();
        if (body[i]) belly = std::min(belly, z);
        if (!foot[i] && z < lowest_other_z) lowest_other_z = z, lowest_other = link.name;
      }
    }
    if (lowest_other_z < ground - 1e-3)
      warning("stance_weights", "link '" + lowest_other + printf_text("' is %.3f m below the lowest foot in the stance: it "
                                                                  "touches the ground, not the feet",
                                                                  ground - lowest_other_z));
    else if (belly < 1e299 && belly - ground < kMinBellyClearanceOfLeg * leg_length)
      warning("stance_weights", printf_text("the body is %.3f m above the ground in the stance, under %.2f of the leg length "
                                       "(%.3f m): too low to step",
                                       belly - ground, kMinBellyClearanceOfLeg, leg_length));
  }
};

}  // namespace

std::string MappingFinding::line(const RobotModel& robot) const {
  return robot.config.path + ": field '" + field + "': " + what;
}

std::vector<MappingFinding> check_mapping(const RobotModel& robot) {
  Checker c(robot);
  if (!c.chains()) return c.found;  // the rest measures legs along their chains
  std::vector<double> q(robot.urdf.links.size(), 0.0), zero(robot.urdf.links.size(), 0.0);
  for (int j = 0; j < robot.joint_count(); ++j) {
    q[robot.joint_link[j]] = robot.stance.joints[j];
    zero[robot.joint_link[j]] = robot.joint_zero[j];
  }
  const std::vector<Eigen::Isometry3d> poses = link_poses(robot.urdf, q);
  c.tags(poses);
  c.mirrors(link_poses(robot.urdf, zero));
  c.clamps();
  c.stance(poses);
  return c.found;
}

}  // namespace locomod::sim
