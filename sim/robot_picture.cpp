#include "sim/robot_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/stance.h"

namespace locomod::sim {
namespace {

constexpr double kPanel = 420;   // px, each view's drawing area
constexpr double kMargin = 60;   // px around it, for labels

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

// One view: robot coordinates (horizontal axis h, vertical axis v, metres) -> panel pixels.
struct View {
  double left, top, scale, h0, v1;
  double x(double h) const { return left + (h - h0) * scale; }
  double y(double v) const { return top + (v1 - v) * scale; }
  std::string line(double h1, double va, double h2, double vb, const std::string& style) const {
    return "<line x1=\"" + num(x(h1)) + "\" y1=\"" + num(y(va)) + "\" x2=\"" + num(x(h2)) + "\" y2=\"" + num(y(vb)) +
           "\" " + style + "/>\n";
  }
  std::string dot(double h, double v, double r, const std::string& style) const {
    return "<circle cx=\"" + num(x(h)) + "\" cy=\"" + num(y(v)) + "\" r=\"" + num(r) + "\" " + style + "/>\n";
  }
  std::string text(double h, double v, const std::string& s, const std::string& anchor = "start") const {
    return "<text x=\"" + num(x(h)) + "\" y=\"" + num(y(v)) + "\" text-anchor=\"" + anchor + "\">" + escaped(s) + "</text>\n";
  }
};

// The body: its shapes' outline in each view.
std::string body_svg(const RobotModel& r, const std::vector<Eigen::Isometry3d>& poses, const View& top,
                     const View& side, double scale) {
  std::string svg;
  for (size_t i = 0; i < r.urdf.links.size(); ++i) {
    bool body = true;
    for (int k = static_cast<int>(i); k > 0 && body; k = r.urdf.links[k].parent) body = !r.urdf.links[k].revolute;
    if (!body) continue;
    for (const UrdfShape& s : r.urdf.links[i].shapes) {
      const Eigen::Isometry3d at = poses[i] * s.origin;
      const auto far = [&](const Eigen::Vector3d& d) { return farthest_point(s, at, d); };
      const double x0 = far(-Eigen::Vector3d::UnitX()).x(), x1 = far(Eigen::Vector3d::UnitX()).x();
      const double y0 = far(-Eigen::Vector3d::UnitY()).y(), y1 = far(Eigen::Vector3d::UnitY()).y();
      const double z0 = far(-Eigen::Vector3d::UnitZ()).z(), z1 = far(Eigen::Vector3d::UnitZ()).z();
      const std::string style = "fill=\"#ddd\" stroke=\"#555\"";
      svg += "<rect x=\"" + num(top.x(x0)) + "\" y=\"" + num(top.y(y1)) + "\" width=\"" + num((x1 - x0) * scale) +
             "\" height=\"" + num((y1 - y0) * scale) + "\" " + style + "/>\n";
      svg += "<rect x=\"" + num(side.x(x0)) + "\" y=\"" + num(side.y(z1)) + "\" width=\"" + num((x1 - x0) * scale) +
             "\" height=\"" + num((z1 - z0) * scale) + "\" " + style + "/>\n";
    }
  }
  return svg;
}

// Legs: hip to foot through each joint, left legs blue, right legs red.
std::string legs_svg(const RobotModel& r, const std::vector<Eigen::Isometry3d>& poses, const View& top,
                     const View& side) {
  std::string svg;
  for (int leg = 0; leg < r.leg_count(); ++leg) {
    const LocomodLeg& t = r.layout.legs[leg].tags;
    const std::string colour = t.side > 0 ? "#2660c0" : "#c03030";
    std::vector<Eigen::Vector3d> points;
    for (int link : r.leg_chain(leg)) points.push_back(poses[link].translation());
    const Eigen::Vector3d foot = r.stance.feet[leg];
    points.push_back(foot);
    const std::string style = "stroke=\"" + colour + "\" stroke-width=\"3\" stroke-linecap=\"round\"";
    for (size_t i = 1; i < points.size(); ++i) {
      svg += top.line(points[i - 1].x(), points[i - 1].y(), points[i].x(), points[i].y(), style);
      if (t.side > 0) svg += side.line(points[i - 1].x(), points[i - 1].z(), points[i].x(), points[i].z(), style);
    }
    for (size_t i = 0; i + 1 < points.size(); ++i) svg += top.dot(points[i].x(), points[i].y(), 3, "fill=\"#333\"");
    svg += top.dot(foot.x(), foot.y(), 5, "fill=\"" + colour + "\"");
    if (t.side > 0) svg += side.dot(foot.x(), foot.z(), 5, "fill=\"" + colour + "\"");
    char phase[32];
    std::snprintf(phase, sizeof phase, "%.3g", t.phase);
    const std::string label = std::to_string(leg) + " " + r.layout.legs[leg].name + " (" +
                              (t.side > 0 ? "left" : "right") + " " + position_name(t.position) + ", phase " + phase + ")";
    svg += "<text x=\"" + num(top.x(foot.x())) + "\" y=\"" + num(top.y(foot.y()) + (t.side > 0 ? -9 : 16)) +
           "\" text-anchor=\"middle\" fill=\"" + colour + "\">" + escaped(label) + "</text>\n";
  }
  return svg;
}

// Sensors: the IMU, and the optic ray to the ground with the body where it stands.
std::string sensors_svg(const RobotModel& r, const std::vector<Eigen::Isometry3d>& poses, const View& top,
                        const View& side, double ground, double span) {
  std::string svg;
  const Eigen::Vector3d imu = poses[r.imu_link] * Eigen::Vector3d(r.config.imu.xyz.data());
  const Eigen::Vector3d optic = poses[r.optic_link] * Eigen::Vector3d(r.config.optic.mount.xyz.data());
  for (const View* v : {&top, &side}) {
    const double vi = v == &top ? imu.y() : imu.z();
    svg += "<rect x=\"" + num(v->x(imu.x()) - 4) + "\" y=\"" + num(v->y(vi) - 4) +
           "\" width=\"8\" height=\"8\" fill=\"#e90\"/>\n" + v->text(imu.x(), vi, "  IMU");
  }
  const double a = r.config.optic.forward_of_down;
  const double reach = (optic.z() - ground) * std::tan(a);
  svg += side.line(optic.x(), optic.z(), optic.x() + reach, ground, "stroke=\"#e90\" stroke-dasharray=\"4 3\"");
  svg += side.dot(optic.x(), optic.z(), 4, "fill=\"#e90\"") + side.text(optic.x(), optic.z() + 0.04 * span, "optic", "middle");
  svg += top.line(optic.x(), optic.y(), optic.x() + reach, optic.y(), "stroke=\"#e90\" stroke-dasharray=\"4 3\"");
  return svg;
}

}  // namespace

std::string stance_picture(const RobotModel& r) {
  std::vector<double> q(r.urdf.links.size(), 0.0);
  for (int j = 0; j < r.joint_count(); ++j) q[r.joint_link[j]] = r.stance.joints[j];
  const std::vector<Eigen::Isometry3d> poses = link_poses(r.urdf, q);
  const BodyExtent e = body_extent(r.urdf, poses);
  // One scale for both views, so that lengths compare.
  const double span = std::max({e.max.x() - e.min.x(), e.max.y() - e.min.y(), e.max.z() - e.min.z(), 1e-3});
  const double scale = kPanel / (1.3 * span);
  const double pad = 0.15 * span;
  const View top{kMargin, kMargin, scale, e.min.x() - pad, e.max.y() + pad};
  const View side{2 * kMargin + kPanel, kMargin, scale, e.min.x() - pad, e.max.z() + pad};
  const double ground = e.min.z();

  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(3 * kMargin + 2 * kPanel) + "\" height=\"" +
                    num(2 * kMargin + kPanel) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"" + num(kMargin) + "\" y=\"20\" font-size=\"14\">" + escaped(r.config.name) +
         " in its neutral stance: from above (x forward, y left) and from the left side (left legs only; x forward, z up)</text>\n";
  svg += top.text(top.h0, top.v1 + 0.02 * span, "from above");
  svg += side.text(side.h0, side.v1 + 0.02 * span, "from the side");
  svg += side.line(side.h0, ground, side.h0 + 1.3 * span, ground, "stroke=\"#8a6\" stroke-width=\"2\"");
  svg += body_svg(r, poses, top, side, scale);
  svg += legs_svg(r, poses, top, side);
  svg += sensors_svg(r, poses, top, side, ground, span);
  svg += "</svg>\n";
  return svg;
}

}  // namespace locomod::sim
