// "campaign" events for the event stream, read from the campaign service.
#pragma once

#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "server/jobs/campaign_service.h"
#include "server/jobs/event_hub.h"

namespace locomod {

/// Publishes a "campaign" event (what GET /campaigns/{id} answers) whenever a campaign's status
/// changes, and {"id", "deleted": true} when one goes. A campaign's state follows from its jobs
/// and from the service's own pass over them, and CampaignService tells no one: so a thread
/// reads its list every `period` and the full status of each campaign that is not over or
/// whose line changed. Stops (joins) when destroyed, within one period.
class CampaignWatch {
 public:
  CampaignWatch(CampaignService& campaigns, EventHub& hub,
                std::chrono::milliseconds period = std::chrono::milliseconds(500));
  ~CampaignWatch();
  CampaignWatch(const CampaignWatch&) = delete;
  CampaignWatch& operator=(const CampaignWatch&) = delete;

 private:
  void run();
  /// One look at every campaign; publishes what changed since the last.
  void scan();

  CampaignService& campaigns_;
  EventHub& hub_;
  const std::chrono::milliseconds period_;
  std::map<std::string, std::string> lines_, statuses_;  // id -> last list line, last status (JSON text)
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;  // last: starts once the rest is there
};

}  // namespace locomod
