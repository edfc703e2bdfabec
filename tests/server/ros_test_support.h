// A private ROS master for a test: `rosmaster --core` on a free port, gone with the test.
#pragma once

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "process_support.h"
#include "server_test_support.h"

namespace locomod::test {

/// True when this build has the ROS bridge and a rosmaster is on PATH (else the caller skips).
inline bool have_ros() {
#if LOCOMOD_TEST_WITH_ROS
  return std::system("command -v rosmaster > /dev/null 2>&1") == 0;
#else
  return false;
#endif
}

/// rosmaster on a free loopback port; uri() is what --ros-master takes.
class RosMaster {
 public:
  explicit RosMaster(const std::string& log) : port_(free_port()), log_(log) { start(); }
  std::string uri() const { return "http://127.0.0.1:" + std::to_string(port_); }
  /// Kills the master (every registration is lost) and starts a new one on the same port.
  void restart() {
    master_.reset();
    start();
  }

 private:
  bool port_open() const {
    return std::system(("bash -c 'exec 3<>/dev/tcp/127.0.0.1/" + std::to_string(port_) + "' 2>/dev/null").c_str()) == 0;
  }
  void start() {
    master_ = std::make_unique<Child>("rosmaster", std::vector<std::string>{"--core", "-p", std::to_string(port_)}, log_);
    // Up once its port answers (rosmaster takes about a second).
    if (!eventually([&] { return port_open(); }, std::chrono::seconds(30)))
      throw std::runtime_error("rosmaster did not open port " + std::to_string(port_) + " in 30 s (log: " + log_ + ")");
  }
  int port_;
  std::string log_;
  std::unique_ptr<Child> master_;
};

}  // namespace locomod::test
