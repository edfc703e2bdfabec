#include "server/deploy/message_kinds.h"

#include <stdexcept>

namespace locomod::deploy {
namespace {

TargetMessage parse_output(const std::string& text, const std::string& where) {
  for (TargetMessage m : {TargetMessage::JointState, TargetMessage::Float64Array, TargetMessage::Trajectory})
    if (text == output_name(m)) return m;
  throw std::invalid_argument(where + " '" + text + "': expected joint_state, float64_array or trajectory");
}

AttitudeMessage parse_attitude(const std::string& text, const std::string& where) {
  for (AttitudeMessage m : {AttitudeMessage::Imu, AttitudeMessage::Odometry})
    if (text == attitude_name(m)) return m;
  throw std::invalid_argument(where + " '" + text + "': expected imu or odometry");
}

}  // namespace

MessageKinds message_kinds(const DeployConfig& deploy, const std::string& output, const std::string& attitude) {
  MessageKinds k;
  if (!deploy.output.empty()) k.targets = parse_output(deploy.output, deploy.path + ": deploy.output");
  if (!deploy.attitude.empty()) k.attitude = parse_attitude(deploy.attitude, deploy.path + ": deploy.attitude");
  if (!output.empty()) k.targets = parse_output(output, "--output");
  if (!attitude.empty()) k.attitude = parse_attitude(attitude, "--attitude");
  return k;
}

const char* output_name(TargetMessage m) {
  switch (m) {
    case TargetMessage::JointState: return "joint_state";
    case TargetMessage::Float64Array: return "float64_array";
    case TargetMessage::Trajectory: return "trajectory";
  }
  return "?";
}

const char* attitude_name(AttitudeMessage m) { return m == AttitudeMessage::Imu ? "imu" : "odometry"; }

}  // namespace locomod::deploy
