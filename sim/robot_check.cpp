#include "sim/robot_check.h"

#include <cmath>
#include <cstdio>

#include "core/controller.h"
#include "core/weight_set_io.h"
#include "core/printf_text.h"

namespace locomod::sim {
namespace {

std::string shape_label(const RobotModel& r, int leg) {
  const UrdfLink& link = r.urdf.links[r.foot_link[leg]];
  const UrdfShape& s = link.shapes[r.foot_shape[leg]];
  static const char* const types[] = {"box", "cylinder", "sphere", "mesh hull"};
  const std::string name = s.name.empty() ? "unnamed " + std::string(types[int(s.type)]) : "'" + s.name + "'";
  const bool chosen = r.config.legs[leg].foot.collision.empty();
  return link.name + " collision " + std::to_string(r.foot_shape[leg]) + " (" + name + (chosen ? ", the lowest" : "") + ")";
}

}  // namespace

StandTest stand_test(const RobotModel& robot, double seconds) {
  Controller controller(stance_set(robot.layout), robot.layout);
  RolloutOptions options;
  options.seconds = seconds;
  StandTest t;
  t.seconds = seconds;
  t.result = run_rollout(robot, Scene{}, controller, options);
  const RolloutMetrics& m = t.result.metrics;
  t.stands = !m.failed && !m.fell && m.height_final_m > 0.5 * robot.stance.standing_height;
  return t;
}

std::string describe_robot(const RobotModel& r, const StandTest& stand) {
  const RobotLayout& l = r.layout;
  std::string out = "robot " + r.config.name + " (" + r.config.path + ", URDF " + r.urdf.path + ")\n";
  if (!r.config.description.empty()) out += "  " + r.config.description + "\n";
  out += printf_text("  %d legs of %d joints, %d weights per set, gait ", l.leg_count(), l.joints_per_leg(),
                l.weights_per_set()) + r.config.gait + printf_text(", mass %.2f kg\n", r.total_mass);
  for (int leg = 0; leg < l.leg_count(); ++leg) {
    const LocomodLeg& t = l.legs[leg].tags;
    out += "  leg " + std::to_string(leg) + " " + l.legs[leg].name + ": " + (t.side > 0 ? "left" : "right") + ", " +
           position_name(t.position) + printf_text(", hip x %+.3f m, phase %.3f\n", t.hip_x_m, t.phase);
    std::string joints;
    for (int g = 0; g < l.joints_per_leg(); ++g) {
      const int j = leg * l.joints_per_leg() + g;
      const JointConfig& jc = r.config.legs[leg].joints[g];
      const double q = r.stance.joints[j];
      joints += "    " + l.joint_groups[g] + " = " + jc.urdf +
                printf_text(": sign %+.0f, zero %.1f deg, clamp [%.1f, %.1f] deg", jc.sign, jc.zero * 180 / M_PI,
                       jc.clamp[0] * 180 / M_PI, jc.clamp[1] * 180 / M_PI) +
                printf_text(", stance %.1f deg\n", q * 180 / M_PI);
    }
    const Eigen::Vector3d& at = r.stance.feet[leg];
    out += joints + "    foot: " + shape_label(r, leg) + printf_text(", in the stance at x %+.3f, y %+.3f m\n", at.x(), at.y());
  }
  const StanceMeasure& s = r.stance;
  out += printf_text("  stance (measured): standing height %.3f m, width %.3f m, height %.3f m, head x %.3f m\n",
                s.standing_height, s.width, s.height, s.head_x) +
         printf_text("  body length %.3f m\n", s.body_length);
  out += printf_text("  sizes used: walk height %.3f m, width %.3f m, height %.3f m, leg length %.3f m\n", l.walk_height_m,
                l.width_m, l.height_m, l.leg_length_m);
  out += printf_text("  head x %.3f m, optic cut-off %.3f m (range to the ground at the walk height %.3f m)\n", r.head_x,
                r.optic_cutoff, s.optic_range);
  const RolloutMetrics& m = stand.result.metrics;
  out += printf_text("  stand test, %.1f s in the stance: ", stand.seconds) +
         (stand.result.failure.empty() ? "" : "failed: " + stand.result.failure + "; ") +
         printf_text("body height %.3f m at the end, tilt %.1f deg, drift %.3f m: ", m.height_final_m, m.tilt_abs_mean_deg,
                std::hypot(m.distance_m, m.lateral_m)) +
         (stand.stands ? "it stands\n" : "it does NOT stand\n");
  return out;
}

}  // namespace locomod::sim
