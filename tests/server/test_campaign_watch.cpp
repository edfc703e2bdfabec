#include <catch2/catch.hpp>

#include "server/jobs/campaign_watch.h"
#include "server_test_support.h"

using namespace locomod;
using namespace std::chrono_literals;
using Wait = EventHub::Subscription::Wait;

namespace {

JobServiceOptions options(const std::string& dir) {
  JobServiceOptions o;
  o.data_dir = dir;
  return o;
}

const nlohmann::json kCampaign = {
    {"format", "locomod.campaign"},
    {"version", 1},
    {"name", "two"},
    {"steps",
     {{{"id", "first"}, {"job", {{"behaviour", "base"}, {"iterations", 4}, {"rollouts", 3}, {"seed", 1}}}},
      {{"id", "second"},
       {"job", {{"behaviour", "base"}, {"iterations", 4}, {"rollouts", 3}, {"seed", 2}}},
       {"with", {{"initial", "@first"}}},
       {"after", {"first"}}}}}};

/// The campaign events until one satisfies `last` (or 20 s pass).
template <typename F>
std::vector<nlohmann::json> campaign_events(EventHub::Subscription& s, F last) {
  std::vector<nlohmann::json> out;
  const auto end = std::chrono::steady_clock::now() + 20s;
  ServerEvent e;
  while (std::chrono::steady_clock::now() < end) {
    if (s.next(e, 100ms) != Wait::event || e.type != "campaign") continue;
    out.push_back(nlohmann::json::parse(e.data));
    if (last(out.back())) break;
  }
  return out;
}

}  // namespace

TEST_CASE("campaign watch: each change of a campaign is one event with its steps, then its deletion", "[campaign_watch]") {
  test::TempDir dir("watch");
  EventHub hub;
  JobService jobs(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>(5ms));
  CampaignService campaigns(jobs, dir.path());
  CampaignWatch watch(campaigns, hub, 20ms);
  auto events = hub.subscribe();
  const std::string id = campaigns.submit(kCampaign);

  const auto seen = campaign_events(*events, [](const nlohmann::json& c) { return c["state"] == "done"; });
  REQUIRE_FALSE(seen.empty());
  CHECK(seen.back()["state"] == "done");
  CHECK(seen.back() == *campaigns.status(id));
  // The second step waited for the first, and both were seen moving on.
  std::vector<std::string> second;
  for (const nlohmann::json& c : seen) {
    CHECK(c["id"] == id);
    REQUIRE(c["steps"].size() == 2);
    const std::string s = c["steps"][1]["state"];
    if (second.empty() || second.back() != s) second.push_back(s);
  }
  CHECK(second.front() == "waiting");
  CHECK(second.back() == "done");
  // Nothing is told twice.
  for (size_t i = 1; i < seen.size(); ++i) CHECK(seen[i] != seen[i - 1]);

  REQUIRE(campaigns.remove(id));
  const auto gone = campaign_events(*events, [](const nlohmann::json& c) { return c.value("deleted", false); });
  REQUIRE_FALSE(gone.empty());
  CHECK(gone.back() == nlohmann::json{{"id", id}, {"deleted", true}});
}

TEST_CASE("campaign watch: a campaign over is not told again, and the watch stops within its period", "[campaign_watch]") {
  test::TempDir dir("watch");
  EventHub hub;
  JobService jobs(options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>());
  CampaignService campaigns(jobs, dir.path());
  const std::string id = campaigns.submit(kCampaign);
  REQUIRE(test::eventually([&] { return campaigns.status(id)->at("state") == "done"; }, 20000ms));
  // Subscribed first: the watch's first look may come before this thread runs again.
  auto events = hub.subscribe();
  auto watch = std::make_unique<CampaignWatch>(campaigns, hub, 20ms);
  // A watch started afterwards tells the campaign once, then nothing more.
  const auto first = campaign_events(*events, [](const nlohmann::json&) { return true; });
  REQUIRE(first.size() == 1);
  ServerEvent e;
  CHECK(events->next(e, 300ms) == Wait::timeout);
  watch.reset();  // a watch that did not stop its thread would never return
}
