#include "server/jobs/campaign_watch.h"

#include <set>

#include <spdlog/spdlog.h>

namespace locomod {

namespace {

bool over(const nlohmann::json& line) {
  const std::string state = line.value("state", "");
  return state == "done" || state == "failed" || state == "cancelled";
}

}  // namespace

CampaignWatch::CampaignWatch(CampaignService& campaigns, EventHub& hub, std::chrono::milliseconds period)
    : campaigns_(campaigns), hub_(hub), period_(period), thread_([this] { run(); }) {}

CampaignWatch::~CampaignWatch() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void CampaignWatch::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    try {
      scan();
    } catch (const std::exception& e) {
      // A failed look (the database busy, say) is only a late event: the next one catches up.
      spdlog::warn("campaign events: {}", e.what());
    }
    lock.lock();
    wake_.wait_for(lock, period_, [this] { return stopping_; });
  }
}

void CampaignWatch::scan() {
  std::set<std::string> seen;
  for (const nlohmann::json& line : campaigns_.list()) {
    const std::string id = line.at("id");
    seen.insert(id);
    const std::string text = line.dump();
    if (over(line) && lines_[id] == text) continue;  // over and unchanged: nothing can move
    lines_[id] = text;
    const auto status = campaigns_.status(id);
    if (!status) continue;  // deleted meanwhile: the next look says so
    std::string now = status->dump();
    if (statuses_[id] == now) continue;
    statuses_[id] = std::move(now);
    hub_.publish("campaign", *status);
  }
  for (auto it = statuses_.begin(); it != statuses_.end();) {
    if (seen.count(it->first)) {
      ++it;
      continue;
    }
    hub_.publish("campaign", {{"id", it->first}, {"deleted", true}});
    lines_.erase(it->first);
    it = statuses_.erase(it);
  }
}

}  // namespace locomod
