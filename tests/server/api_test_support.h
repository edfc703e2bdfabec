// What the HTTP API's tests share: an HttpApi served on a free loopback port for a test's life.
#pragma once

#include <string>
#include <thread>

#include "server/jobs/http_api.h"

namespace locomod::test {

/// A job service's options with only its data folder set.
inline JobServiceOptions job_options(const std::string& data_dir) {
  JobServiceOptions o;
  o.data_dir = data_dir;
  return o;
}

/// Binds `api` to a free loopback port and serves it from its own thread until destroyed.
class Serving {
 public:
  explicit Serving(HttpApi& api) : api_(api), port_(api.bind("127.0.0.1", 0)), thread_([this] { api_.serve(); }) {}
  ~Serving() {
    api_.stop();
    thread_.join();
  }
  Serving(const Serving&) = delete;
  Serving& operator=(const Serving&) = delete;
  int port() const { return port_; }

 private:
  HttpApi& api_;
  int port_;
  std::thread thread_;
};

}  // namespace locomod::test
