#include <catch2/catch.hpp>

#include "server/jobs/campaign_store.h"
#include "server_test_support.h"

using namespace locomod;

TEST_CASE("campaign store: campaigns are kept in order with their file and state, and removed", "[campaign_store]") {
  test::TempDir dir("campaign-store");
  const nlohmann::json file = {{"format", "locomod.campaign"}, {"steps", nlohmann::json::array()}};
  {
    CampaignStore store(dir.path() + "/locomod.db");
    store.create("b000000000000000", "second", file);
    store.create("a000000000000000", "first", file);
    store.set_state("b000000000000000", "failed", "a step failed");
  }
  CampaignStore store(dir.path() + "/locomod.db");  // a new process finds them
  const std::vector<StoredCampaign> all = store.list();
  REQUIRE(all.size() == 2);
  CHECK(all[0].name == "second");  // in the order they were created, not by id
  CHECK(all[0].state == "failed");
  CHECK(all[0].error == "a step failed");
  CHECK(all[0].file == file);
  CHECK(all[1].state == "running");
  CHECK(all[1].updated >= all[1].created);
  CHECK(store.remove("a000000000000000"));
  CHECK_FALSE(store.remove("a000000000000000"));
  CHECK_FALSE(store.get("a000000000000000"));
  CHECK(store.get("b000000000000000")->name == "second");
}
