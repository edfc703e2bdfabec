#include "sim/robot_init_clamps.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/controller.h"
#include "sim/robot_mapping_check.h"
#include "sim/stance.h"
#include "core/printf_text.h"

namespace locomod::sim {
namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kStep = 0.5 * kDeg;  // the sweep's resolution
constexpr int kMaxSteps = 360;        // at most 180 deg from the stance

// `v` with `decimals` places, as the notes write numbers.
std::string fixed(double v, int decimals = 1) { return printf_text("%.*f", decimals, v); }

const std::string kLeast = "the body within " + fixed(kMinBellyClearanceOfLeg, 2) + " leg of the ground";

struct Sweeper {
  explicit Sweeper(const RobotModel& robot)
      : r(robot), groups(static_cast<int>(robot.config.joint_groups.size())), q(robot.urdf.links.size(), 0.0),
        body(robot.urdf.links.size(), false), foot(robot.urdf.links.size(), false) {
    for (int j = 0; j < r.joint_count(); ++j) q[r.joint_link[j]] = r.stance.joints[j];
    for (int f : r.foot_link) foot[f] = true;
    for (size_t i = 0; i < r.urdf.links.size(); ++i)
      body[i] = i == 0 || (!r.urdf.links[i].revolute && body[r.urdf.links[i].parent]);
  }
  const RobotModel& r;
  const int groups;
  std::vector<double> q;  // the stance, URDF convention, per link
  std::vector<bool> body, foot;

  double joint_q(int j, double c) const { return r.joint_sign[j] * c + r.joint_zero[j]; }
  bool within_limits(int j, double c) const {
    const auto& lim = r.urdf.links[r.joint_link[j]].limit;
    const double v = joint_q(j, c);
    return v >= lim[0] && v <= lim[1];
  }
  Eigen::Vector3d foot_point(const std::vector<Eigen::Isometry3d>& poses, int leg) const {
    const UrdfShape& s = r.urdf.links[r.foot_link[leg]].shapes[r.foot_shape[leg]];
    return lowest_point(s, poses[r.foot_link[leg]] * s.origin);
  }

  // The body's lowest point above the lowest foot with the body level; -inf when a leg's other
  // link is below the feet (the leg stands on its knee, not its foot).
  double clearance(const std::vector<double>& pose) const {
    const std::vector<Eigen::Isometry3d> poses = link_poses(r.urdf, pose);
    double belly = std::numeric_limits<double>::infinity(), other = belly, ground = belly;
    for (int leg = 0; leg < r.leg_count(); ++leg) ground = std::min(ground, foot_point(poses, leg).z());
    for (size_t i = 0; i < r.urdf.links.size(); ++i)
      for (const UrdfShape& s : r.urdf.links[i].shapes) {
        const double z = lowest_point(s, poses[i] * s.origin).z();
        if (body[i]) belly = std::min(belly, z);
        else if (!foot[i]) other = std::min(other, z);
      }
    if (!std::isfinite(belly)) belly = poses[0].translation().z();
    return other < ground - 1e-3 ? -std::numeric_limits<double>::infinity() : belly - ground;
  }
  double clearance_with_group(int g, double c) const {
    std::vector<double> pose = q;
    for (int leg = 0; leg < r.leg_count(); ++leg) pose[r.joint_link[leg * groups + g]] = joint_q(leg * groups + g, c);
    return clearance(pose);
  }
  bool group_within_limits(int g, double c) const {
    for (int leg = 0; leg < r.leg_count(); ++leg)
      if (!within_limits(leg * groups + g, c)) return false;
    return true;
  }

  // A tilting group from the stance angle `s` in direction `d`: the last angle before the body
  // comes within `least` of the ground, or past the highest stance, or the URDF's limits.
  double tilt_end(int g, double s, int d, double least, std::string& why) const {
    double c = s, h = clearance_with_group(g, s);
    bool rising = false;
    why = "180 deg from the stance";
    for (int k = 1; k <= kMaxSteps; ++k) {
      const double next = s + d * k * kStep;
      if (!group_within_limits(g, next)) return why = "the URDF's limit", c;
      const double hn = clearance_with_group(g, next);
      if (hn < least) return why = kLeast, c;
      if (k == 1) rising = hn > h;
      if (rising && hn < h) return why = "the body at its highest", c;
      c = next, h = hn;
    }
    return c;
  }

  // A yaw of leg `leg` from `s` in direction `d`: its foot's x moves at most half-way to the
  // next stance foot on its side that way (or, at the end of the side, as far as the other way
  // allows), and no farther than its farthest along x.
  double yaw_end(int leg, int g, double s, int d, double ahead, double behind, std::string& why) const {
    const int j = leg * groups + g;
    std::vector<double> pose = q;
    const auto x_at = [&](double c) {
      pose[r.joint_link[j]] = joint_q(j, c);
      return foot_point(link_poses(r.urdf, pose), leg).x();
    };
    const double x0 = x_at(s);
    double c = s, moved = 0;
    why = "180 deg from the stance";
    for (int k = 1; k <= kMaxSteps; ++k) {
      const double next = s + d * k * kStep;
      if (!within_limits(j, next)) return why = "the URDF's limit", c;
      const double dx = x_at(next) - x0;
      const double room = 0.5 * (dx > 0 ? ahead : behind);
      if (std::abs(dx) > room) return why = "half-way to the next foot", c;
      if (std::abs(dx) < moved) return why = "the foot's farthest fore or aft", c;
      c = next, moved = std::abs(dx);
    }
    return c;
  }
};

}  // namespace

KinematicClamps kinematic_clamps(const RobotModel& robot) {
  const Sweeper sw(robot);
  const int groups = sw.groups;
  KinematicClamps out;
  out.clamp.resize(robot.joint_count());
  const std::vector<Eigen::Isometry3d> poses = link_poses(robot.urdf, sw.q);
  const double least = kMinBellyClearanceOfLeg * robot.layout.leg_length_m;
  const double stance_clearance = sw.clearance(sw.q);
  for (int g = 0; g < groups; ++g) {
    const std::string& name = robot.config.joint_groups[g];
    const double s = mean_kernel_sum() * robot.config.stance[g];
    const int link0 = robot.joint_link[g];
    const bool yaw = std::abs((poses[link0].linear() * robot.urdf.links[link0].axis).z()) > 0.7;
    const auto set = [&](int leg, double lo, double hi) {
      const int j = leg * groups + g;
      const double a = sw.joint_q(j, lo), b = sw.joint_q(j, hi);
      out.clamp[j] = {std::min(a, b), std::max(a, b)};
    };
    if (!yaw) {
      if (stance_clearance < least) {
        for (int leg = 0; leg < robot.leg_count(); ++leg)
          out.clamp[leg * groups + g] = robot.urdf.links[robot.joint_link[leg * groups + g]].limit;
        out.notes.push_back(name + ": the URDF's limits (in the stance, " + kLeast + " already)");
        continue;
      }
      std::string why_lo, why_hi;
      const double lo = sw.tilt_end(g, s, -1, least, why_lo), hi = sw.tilt_end(g, s, +1, least, why_hi);
      for (int leg = 0; leg < robot.leg_count(); ++leg) set(leg, lo, hi);
      out.notes.push_back(name + ": controller " + fixed(lo / kDeg) + " to " + fixed(hi / kDeg) + " deg about the stance's " + fixed(s / kDeg) +
                          " on every leg (down to " + why_lo + ", up to " + why_hi + ")");
      continue;
    }
    std::string line = name + ": each foot at most half-way fore and aft to the next foot on its side, controller angles";
    for (int leg = 0; leg < robot.leg_count(); ++leg) {
      const double x0 = robot.stance.feet[leg].x(), inf = std::numeric_limits<double>::infinity();
      double ahead = inf, behind = inf;
      for (int other = 0; other < robot.leg_count(); ++other) {
        if (robot.config.legs[other].side != robot.config.legs[leg].side) continue;
        const double dx = robot.stance.feet[other].x() - x0;
        if (dx > 1e-6) ahead = std::min(ahead, dx);
        if (dx < -1e-6) behind = std::min(behind, -dx);
      }
      if (!std::isfinite(ahead)) ahead = behind;
      if (!std::isfinite(behind)) behind = ahead;
      std::string why_lo, why_hi;
      const double lo = sw.yaw_end(leg, g, s, -1, ahead, behind, why_lo), hi = sw.yaw_end(leg, g, s, +1, ahead, behind, why_hi);
      set(leg, lo, hi);
      line += (leg ? "; " : " ") + robot.config.legs[leg].name + " " + fixed(lo / kDeg) + " to " + fixed(hi / kDeg) +
              " deg (" + why_lo + " / " + why_hi + ")";
    }
    out.notes.push_back(line);
  }
  return out;
}

}  // namespace locomod::sim
