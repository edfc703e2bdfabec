// A RobotLink on a test's own clock (the test writes sensor messages and reads what was sent), and
// a SimLink played by a test as the controller's side.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "server/deploy/robot_link.h"
#include "server/deploy/sim_link.h"

namespace locomod::test {

class FakeRobotLink : public deploy::RobotLink {
 public:
  double now = 0;
  deploy::SensorSnapshot snapshot;
  std::vector<std::string> commands;
  std::vector<std::vector<double>> sent;
  std::vector<double> sent_at;
  std::vector<std::string> statuses;
  bool taken = true;  // someone subscribes to the targets
  bool record = true;  // keep every target sent (false: only the last, without allocating)
  std::vector<double> last;

  double now_s() override { return now; }
  bool sleep_until(double t) override {
    now = std::max(now, t);
    return true;
  }
  bool ok() override { return true; }
  void read_sensors(deploy::SensorSnapshot& into) override { into = snapshot; }
  std::vector<std::string> take_commands() override {
    std::vector<std::string> c;
    c.swap(commands);
    return c;
  }
  void send_targets(const std::vector<double>& q) override {
    last = q;
    if (!record) return;
    sent.push_back(q);
    sent_at.push_back(now);
  }
  void send_status(const std::string& json) override { statuses.push_back(json); }
  bool targets_taken() override { return taken; }
  std::string topic(const std::string& role) const override { return "/robot/" + role; }

  /// An IMU message now: level, facing `yaw`; NaN everywhere when `nan`.
  void imu(double yaw = 0, bool nan = false) {
    snapshot.imu.value.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    if (nan) snapshot.imu.value.orientation.coeffs().setConstant(std::numeric_limits<double>::quiet_NaN());
    snapshot.imu.received_s = now;
    ++snapshot.imu.count;
  }
  /// Measured joints now (URDF convention, controller order).
  void joints(const std::vector<double>& q) {
    snapshot.joints.value = q;
    snapshot.joints.received_s = now;
    ++snapshot.joints.count;
  }
  void range(double r = std::numeric_limits<double>::infinity()) {
    snapshot.range.value = r;
    snapshot.range.received_s = now;
    ++snapshot.range.count;
  }
};

/// The controller's side of a SimLink: the neutral stance as targets, a status the test sets,
/// and every reading and command kept.
struct FakeSimLink : deploy::SimLink {
  std::vector<deploy::RobotReadings> published;
  std::vector<std::string> commands;
  std::vector<double> stance;
  std::string status;
  uint64_t count = 0;
  bool ok() override { return true; }
  void publish(const deploy::RobotReadings& r) override { published.push_back(r); }
  void publish_clock(double) override {}
  std::optional<std::vector<double>> latest_targets(uint64_t* n) override {
    *n = ++count;
    return stance;
  }
  std::optional<std::string> latest_status(double* received_s) override {
    if (received_s) *received_s = 0;
    if (status.empty()) return std::nullopt;
    return status;
  }
  void send_command(const std::string& c) override { commands.push_back(c); }
};

}  // namespace locomod::test
