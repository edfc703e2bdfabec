#include <catch2/catch.hpp>

#include <map>
#include <thread>

#include "server/execution/training_job.h"
#include "server/jobs/storage_full.h"
#include "server/jobs/work_routes.h"
#include "server_test_support.h"

using namespace locomod;

namespace {

/// Work kept in a map, served by the shared routes on a free loopback port.
struct Fixture {
  std::map<std::string, std::string> states = {{"job-0123456789abcdef", "running"}};
  std::string refuse;  // what the next submission throws: "", "job" (JobError) or "full"
  ListQuery asked;     // what the last GET /things asked for
  httplib::Server server;
  int port = 0;
  std::thread thread;

  Fixture() {
    http::add_submit_route(server, "/things", "thing", [this](const nlohmann::json& body) -> std::string {
      if (refuse == "job") throw JobError("submitted thing", {"field 'x': bad"});
      if (refuse == "full") throw StorageFull("no room");
      states["job-00000000000000aa"] = body.at("state");
      return "job-00000000000000aa";
    });
    http::add_work_routes(server, "/things", IdKind::job,
                          {ListSchema{{{"state", {"state = ?", {"running", "cancelled"}}}}, {{"id", "id"}}, {"id"}},
                           [this](const ListQuery& q) {
                             asked = q;
                             ListPage<nlohmann::json> out;
                             for (const auto& [id, state] : states) out.rows.push_back(id);
                             out.total = int64_t(states.size()) + 10;
                             return out;
                           },
                           [this](const std::string& id) -> std::optional<nlohmann::json> {
                             if (!states.count(id)) return std::nullopt;
                             return nlohmann::json{{"id", id}, {"state", states[id]}};
                           },
                           [this](const std::string& id) {
                             if (!states.count(id)) return false;
                             states[id] = "cancelled";
                             return true;
                           },
                           [this](const std::string& id) { return states.erase(id) > 0; }});
    port = server.bind_to_any_port("127.0.0.1");
    thread = std::thread([this] { server.listen_after_bind(); });
    REQUIRE(test::eventually([this] { return server.is_running(); }));
  }
  ~Fixture() {
    server.stop();
    thread.join();
  }
  nlohmann::json answer(const httplib::Result& r, int status) {
    REQUIRE(r);
    CHECK(r->status == status);
    return nlohmann::json::parse(r->body);
  }
};

}  // namespace

TEST_CASE("work routes: list, get, cancel and delete by id of the kind, other ids are 404", "[work_routes]") {
  Fixture f;
  httplib::Client c("127.0.0.1", f.port);
  CHECK(f.answer(c.Get("/things"), 200)["things"] == nlohmann::json{"job-0123456789abcdef"});
  CHECK(f.answer(c.Get("/things/job-0123456789abcdef"), 200)["state"] == "running");
  CHECK(f.answer(c.Post("/things/job-0123456789abcdef/cancel", "", "application/json"), 200)["state"] == "cancelled");
  const std::string wrong_kind = f.answer(c.Get("/things/eval-0123456789abcdef"), 404)["error"];
  CHECK(wrong_kind.find("'job-' and 16 hex digits") != std::string::npos);
  CHECK(f.answer(c.Get("/things/job-ffffffffffffffff"), 404)["error"] == "no job 'job-ffffffffffffffff'");
  CHECK(f.answer(c.Delete("/things/job-0123456789abcdef"), 200)["deleted"] == "job-0123456789abcdef");
  f.answer(c.Delete("/things/job-0123456789abcdef"), 404);
  f.answer(c.Post("/things/job-0123456789abcdef/cancel", "", "application/json"), 404);
}

TEST_CASE("work routes: a submission is 201 with its id, 400 with the problems, 507 without room", "[work_routes]") {
  Fixture f;
  httplib::Client c("127.0.0.1", f.port);
  CHECK(f.answer(c.Post("/things", R"({"state": "queued"})", "application/json"), 201)["id"] == "job-00000000000000aa");
  CHECK(f.states["job-00000000000000aa"] == "queued");
  f.refuse = "job";
  const nlohmann::json refused = f.answer(c.Post("/things", "{}", "application/json"), 400);
  CHECK(refused["error"] == "invalid thing");
  CHECK(refused["problems"] == nlohmann::json{"field 'x': bad"});
  f.refuse = "full";
  f.answer(c.Post("/things", "{}", "application/json"), 507);
}

TEST_CASE("work routes: the list answers its page and total, a bad query parameter is a 400 naming it",
          "[work_routes]") {
  Fixture f;
  httplib::Client c("127.0.0.1", f.port);
  const nlohmann::json page = f.answer(c.Get("/things?state=running&sort=-id&limit=5&offset=2"), 200);
  CHECK(page["things"] == nlohmann::json{"job-0123456789abcdef"});
  CHECK(page["total"] == 11);
  CHECK(f.asked.values == std::vector<std::string>{"running"});
  CHECK(f.asked.order_by == "id DESC, seq DESC");
  CHECK(f.asked.limit == 5);
  CHECK(f.asked.offset == 2);
  CHECK(f.answer(c.Get("/things?limit=many"), 400)["error"] ==
        "parameter 'limit': a whole number from 1 to 1000, not 'many'");
  CHECK(f.answer(c.Get("/things?state=lost"), 400)["error"] ==
        "parameter 'state': unknown value 'lost' (known: running, cancelled)");
  CHECK(f.answer(c.Get("/things?robot=morf"), 400)["error"].get<std::string>().find("unknown parameter 'robot'") == 0);
}
