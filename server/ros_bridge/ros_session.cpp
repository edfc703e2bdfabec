#include "server/ros_bridge/ros_session.h"

#include <pthread.h>
#include <ros/network.h>
#include <ros/xmlrpc_manager.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "server/deploy/monotonic_clock.h"

namespace locomod::ros_bridge {
namespace {

// Wall seconds without a /clock tick after which a runtime on sim time gives up waiting.
constexpr double kClockSilence = 2.0;
constexpr double kClockResolution = 1e-6;  // s
constexpr double kIdleEvery = 0.1;         // wall s
constexpr auto kWatchEvery = std::chrono::milliseconds(500);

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
  if (sim_time_) keep_registered(clock_sub_.getTopic(), ros::message_traits::datatype<rosgraph_msgs::Clock>(), false);
  spinner_ = std::make_unique<ros::AsyncSpinner>(1);
  spinner_->start();
  watcher_ = std::thread([this] { watch_master(); });
}

RosSession::~RosSession() {
  {
    std::lock_guard<std::mutex> lock(watch_mutex_);
    stopping_ = true;
  }
  watch_stop_.notify_all();
  watcher_.join();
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

void RosSession::keep_registered(const std::string& topic, const std::string& type, bool publishes) {
  std::lock_guard<std::mutex> lock(registrations_mutex_);
  registrations_.push_back({topic, type, publishes});
}

void RosSession::watch_master() {
  // XML-RPC to the master takes milliseconds: never at the loop's real-time priority.
  sched_param normal{};
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
  bool lost = false;
  std::unique_lock<std::mutex> lock(watch_mutex_);
  while (!watch_stop_.wait_for(lock, kWatchEvery, [this] { return stopping_; })) {
    if (!ros::master::check()) {
      if (!lost) std::fprintf(stderr, "ros: the master at %s does not answer: the topics connected go on; "
                                      "waiting for it\n", ros::master::getURI().c_str());
      lost = true;
      continue;
    }
    {
      std::lock_guard<std::mutex> registered(registrations_mutex_);
      if (registrations_.empty()) continue;  // a master knows a node by its topics only
    }
    XmlRpc::XmlRpcValue args, result, payload;
    args[0] = ros::this_node::getName();
    args[1] = ros::this_node::getName();
    if (ros::master::execute("lookupNode", args, result, payload, false)) {
      if (lost) std::fprintf(stderr, "ros: the master at %s answers again\n", ros::master::getURI().c_str());
      lost = false;
      continue;
    }
    // A master that answers but does not know this node started anew: say where our topics are.
    const bool done = register_again();
    std::fprintf(stderr, "ros: the master at %s was restarted: %s\n", ros::master::getURI().c_str(),
                 done ? "this node's topics are registered again" : "registering this node's topics failed; trying again");
    lost = !done;
  }
}

bool RosSession::register_again() {
  std::vector<Registration> all;
  {
    std::lock_guard<std::mutex> lock(registrations_mutex_);
    all = registrations_;
  }
  const std::string me = ros::this_node::getName(), uri = ros::XMLRPCManager::instance()->getServerURI();
  std::string host;
  uint32_t port = 0;
  ros::network::splitURI(uri, host, port);
  for (const Registration& r : all) {
    XmlRpc::XmlRpcValue args, result, payload;
    args[0] = me;
    args[1] = r.topic;
    args[2] = r.type;
    args[3] = uri;
    if (!ros::master::execute(r.publishes ? "registerPublisher" : "registerSubscriber", args, result, payload, false))
      return false;
    if (r.publishes || payload.getType() != XmlRpc::XmlRpcValue::TypeArray || payload.size() == 0) continue;
    // The publishers the master knows now: told as the master tells a subscriber of new ones.
    XmlRpc::XmlRpcValue update, answer;
    update[0] = "/master";
    update[1] = r.topic;
    update[2] = payload;
    XmlRpc::XmlRpcClient self(host.c_str(), int(port), "/");
    self.execute("publisherUpdate", update, answer);
  }
  return true;
}

ros::Time RosSession::stamp() const {
  if (!sim_time_) return ros::Time::now();
  return ros::Time(now_s() + kSimClockOrigin);
}

}  // namespace locomod::ros_bridge
