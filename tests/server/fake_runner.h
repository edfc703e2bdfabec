// A TaskRunner without physics for the Redis tests: fake_outcome, counted per worker process.
#pragma once

#include <atomic>
#include <mutex>
#include <set>
#include <string>

#include "server/cluster/redis_worker.h"
#include "server_test_support.h"

namespace locomod::test {

class FakeRunner : public TaskRunner {
 public:
  RolloutOutcome run(const std::string& job_id, const std::string& job_json, const RolloutTask& task) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!known_.count(job_id)) {
      if (nlohmann::json::parse(job_json).value("name", "") == "unbuildable") throw std::runtime_error("no such plugin");
      known_.insert(job_id);
    }
    ++runs;
    return fake_outcome(task);
  }
  bool knows(const std::string& job_id) override {
    std::lock_guard<std::mutex> lock(mutex_);
    return known_.count(job_id) > 0;
  }
  void forget(const std::string& job_id) override {
    std::lock_guard<std::mutex> lock(mutex_);
    known_.erase(job_id);
  }
  std::atomic<int> runs{0};

 private:
  std::mutex mutex_;
  std::set<std::string> known_;
};

}  // namespace locomod::test
