// A private ROS master for a test: `rosmaster --core` on a free port, gone with the test.
#pragma once

#include <cstdlib>
#include <string>

#include "process_support.h"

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
  explicit RosMaster(const std::string& log) : port_(free_port()), master_("rosmaster", {"--core", "-p", std::to_string(port_)}, log) {
    // Up once its port answers (rosmaster takes about a second).
    for (int i = 0; i < 100 && !port_open(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::string uri() const { return "http://127.0.0.1:" + std::to_string(port_); }

 private:
  bool port_open() const {
    return std::system(("bash -c 'exec 3<>/dev/tcp/127.0.0.1/" + std::to_string(port_) + "' 2>/dev/null").c_str()) == 0;
  }
  int port_;
  Child master_;
};

}  // namespace locomod::test
