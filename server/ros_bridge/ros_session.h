// One process's connection to a ROS 1 master: roscpp initialised once, a spinner thread for the
// callbacks, and the clock (monotonic time, or /clock when following a simulator).
#pragma once

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace locomod::ros_bridge {

/// How to reach the master. An empty master_uri uses ROS_MASTER_URI.
struct RosSessionOptions {
  std::string node_name;
  std::string master_uri;
  double connect_timeout_s = 10;
  /// Follow /clock instead of the monotonic clock; also on when the /use_sim_time parameter is true.
  bool use_sim_time = false;
};

/// The process's ROS node. Not copyable; one per process (roscpp allows one init). It watches
/// the master: when one restarted forgot this node, the node's topics are registered again (the
/// connections between nodes outlive a master; a node started afterwards could not find them).
class RosSession {
 public:
  /// Throws std::runtime_error when no master answers within connect_timeout_s.
  explicit RosSession(const RosSessionOptions& options);
  ~RosSession();
  RosSession(const RosSession&) = delete;
  RosSession& operator=(const RosSession&) = delete;

  ros::NodeHandle& node() { return *node_; }
  /// Stops the callback thread: call before the objects the callbacks write to are destroyed.
  void stop_callbacks() { spinner_->stop(); }
  bool ok() const;
  bool sim_time() const { return sim_time_; }
  /// Seconds: simulated time when following /clock (0 before its first tick), else CLOCK_MONOTONIC.
  double now_s() const;
  /// False when ROS shut down, or on sim time when /clock has been still for 2 wall seconds;
  /// on sim time `idle` runs every 100 ms of waiting.
  bool sleep_until(double t_s, const std::function<void()>& idle = {});
  /// A message stamp for now: /clock, or the wall time.
  ros::Time stamp() const;
  /// Remembers a topic this node publishes or subscribes (resolved name, message type), to
  /// register it again with a restarted master.
  void keep_registered(const std::string& topic, const std::string& type, bool publishes);

 private:
  struct Registration {
    std::string topic, type;
    bool publishes;
  };
  void on_clock(const rosgraph_msgs::Clock::ConstPtr& m);
  /// Every 0.5 s: is the master there, and does it know this node? Runs at normal priority.
  void watch_master();
  bool register_again();

  std::mutex registrations_mutex_;
  std::vector<Registration> registrations_;
  std::mutex watch_mutex_;
  std::condition_variable watch_stop_;
  bool stopping_ = false;
  std::thread watcher_;

  std::unique_ptr<ros::NodeHandle> node_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  ros::Subscriber clock_sub_;
  bool sim_time_ = false;
  mutable std::mutex clock_mutex_;
  std::condition_variable clock_moved_;
  double clock_s_ = 0;
  double clock_wall_s_ = 0;  // monotonic time of the last tick
};

/// /clock starts here, not at 0: ROS reads time 0 as "not set yet".
inline constexpr double kSimClockOrigin = 1.0;

}  // namespace locomod::ros_bridge
