#include "server/ros_bridge/ros_session.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "server/deploy/monotonic_clock.h"

namespace locomod::ros_bridge {
namespace {

// Wall seconds without a /clock tick after which a runtime on sim time gives up waiting.
constexpr double kClockSilence = 2.0;
constexpr double kClockResolution = 1e-6;  // s
constexpr double kIdleEvery = 0.1;         // wall s

}  // namespace

RosSession::RosSession(const RosSessionOptions& options) {
  ros::M_string remappings;
  if (!options.master_uri.empty()) remappings["__master"] = options.master_uri;
  // Ctrl-C is the command's to handle (the runtime stops into the stance first).
  ros::init(remappings, options.node_name, ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
  const double give_up = deploy::monotonic_now_s() + options.connect_timeout_s;
  while (!ros::master::check()) {
    if (deploy::monotonic_now_s() > give_up)
      throw std::runtime_error("no ROS master answers at " + ros::master::getURI() +
                               " (start one with `roscore`, or set ROS_MASTER_URI or --ros-master)");
    deploy::monotonic_sleep_until(deploy::monotonic_now_s() + 0.1);
  }
  node_ = std::make_unique<ros::NodeHandle>();
  bool param_sim_time = false;
  ros::param::get("/use_sim_time", param_sim_time);
  sim_time_ = options.use_sim_time || param_sim_time;
  if (sim_time_)
    clock_sub_ = node_->subscribe("/clock", 10, &RosSession::on_clock, this, ros::TransportHints().tcpNoDelay());
  spinner_ = std::make_unique<ros::AsyncSpinner>(1);
  spinner_->start();
}

RosSession::~RosSession() {
  spinner_->stop();
  clock_sub_.shutdown();
  node_.reset();
  ros::shutdown();
}

bool RosSession::ok() const { return ros::ok(); }

void RosSession::on_clock(const rosgraph_msgs::Clock::ConstPtr& m) {
  {
    std::lock_guard<std::mutex> lock(clock_mutex_);
    clock_s_ = m->clock.toSec() - kSimClockOrigin;
    clock_wall_s_ = deploy::monotonic_now_s();
  }
  clock_moved_.notify_all();
}

double RosSession::now_s() const {
  if (!sim_time_) return deploy::monotonic_now_s();
  std::lock_guard<std::mutex> lock(clock_mutex_);
  return clock_s_;
}

bool RosSession::sleep_until(double t_s, const std::function<void()>& idle) {
  if (!sim_time_) {
    deploy::monotonic_sleep_until(t_s);
    return ros::ok();
  }
  std::unique_lock<std::mutex> lock(clock_mutex_);
  const double began = deploy::monotonic_now_s();
  double next_idle = began + kIdleEvery;
  // A tick arrives in whole nanoseconds: the deadline it meets may be a hair past it.
  while (clock_s_ < t_s - kClockResolution) {
    if (!ros::ok()) return false;
    clock_moved_.wait_for(lock, std::chrono::milliseconds(20));
    // Ticks of a waiting simulator may repeat one time for ever: idle goes by the wall clock.
    if (idle && deploy::monotonic_now_s() >= next_idle) {
      next_idle += kIdleEvery;
      lock.unlock();
      idle();
      lock.lock();
    }
    // The simulator is gone: no tick for a while, counted from the last one or from this wait.
    if (deploy::monotonic_now_s() - std::max(clock_wall_s_, began) > kClockSilence) return false;
  }
  return ros::ok();
}

ros::Time RosSession::stamp() const {
  if (!sim_time_) return ros::Time::now();
  return ros::Time(now_s() + kSimClockOrigin);
}

}  // namespace locomod::ros_bridge
