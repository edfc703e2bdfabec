#include <catch2/catch.hpp>

#include <thread>

#include "server/jobs/campaign_service.h"
#include "server_test_support.h"
// Last: httplib brings glibc's <resolv.h>, whose macros break the Eigen headers above.
#include "process_support.h"
#include "api_test_support.h"
#include "server/jobs/http_api.h"

using namespace locomod;

namespace {

/// Job and campaign services behind the API (rollouts made up), on a free loopback port.
struct Fixture {
  Fixture()
      : dir("campaign-routes"),
        jobs(test::job_options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>()),
        campaigns(jobs, dir.path()),
        api(services(), "") {
    client = std::make_unique<httplib::Client>("127.0.0.1", port);
    REQUIRE(test::eventually([&] { return bool(client->Get("/health")); }));
  }
  ApiServices services() {
    ApiServices s{jobs};
    s.campaigns = &campaigns;
    return s;
  }
  nlohmann::json get(const std::string& path, int status = 200) {
    const auto r = client->Get(path.c_str());
    REQUIRE(r);
    CHECK(r->status == status);
    return nlohmann::json::parse(r->body);
  }

  test::TempDir dir;
  JobService jobs;
  CampaignService campaigns;
  HttpApi api;
  test::Serving serving{api};
  int port = serving.port();
  std::unique_ptr<httplib::Client> client;
};

const nlohmann::json kCampaign = {
    {"format", "locomod.campaign"},
    {"version", 1},
    {"name", "two"},
    {"steps",
     {{{"id", "base"}, {"job", {{"behaviour", "base"}, {"iterations", 3}, {"rollouts", 2}}}},
      {{"id", "module"},
       {"job", {{"behaviour", "obstacle"}, {"iterations", 3}, {"rollouts", 2}}},
       {"with", {{"base", "@base"}}}}}}};

}  // namespace

TEST_CASE("campaign routes: submit a campaign, follow its steps to done, list it, delete it", "[campaign_routes]") {
  Fixture f;
  const auto posted = f.client->Post("/campaigns", kCampaign.dump(), "application/json");
  REQUIRE(posted);
  REQUIRE(posted->status == 201);
  const std::string id = nlohmann::json::parse(posted->body)["id"];
  REQUIRE(test::eventually([&] { return f.get("/campaigns/" + id)["state"] == "done"; }));
  const nlohmann::json c = f.get("/campaigns/" + id);
  CHECK(c["name"] == "two");
  CHECK(c["steps"][1]["after"] == nlohmann::json::array({"base"}));
  CHECK(c["steps"][1]["job"] == step_job_id(id, "module"));
  CHECK(f.get("/jobs/" + c["steps"][1]["job"].get<std::string>())["state"] == "done");
  CHECK(f.get("/campaigns")["campaigns"][0]["steps_done"] == 2);
  CHECK(f.client->Post(("/campaigns/" + id + "/cancel").c_str(), "", "application/json")->status == 200);
  CHECK(f.get("/campaigns/" + id)["state"] == "done");  // a campaign already over keeps its state
  CHECK(f.client->Delete(("/campaigns/" + id).c_str(), "", "application/json")->status == 200);
  f.get("/campaigns/" + id, 404);
  CHECK(f.get("/jobs")["jobs"].empty());
}

TEST_CASE("campaign routes: a bad campaign is a 400 naming its fields, a bad id a 404", "[campaign_routes]") {
  Fixture f;
  nlohmann::json bad = kCampaign;
  bad["steps"][1]["with"]["base"] = "@nowhere";
  const auto r = f.client->Post("/campaigns", bad.dump(), "application/json");
  REQUIRE(r);
  CHECK(r->status == 400);
  const nlohmann::json answer = nlohmann::json::parse(r->body);
  CHECK(answer["error"] == "invalid campaign");
  CHECK(answer["problems"][0].get<std::string>().find("names no step 'nowhere'") != std::string::npos);
  CHECK(f.get("/campaigns/not-an-id", 404)["error"].get<std::string>().find("16 hex digits") != std::string::npos);
  f.get("/campaigns/0123456789abcdef", 404);
  CHECK(f.get("/campaigns")["campaigns"].empty());
}
