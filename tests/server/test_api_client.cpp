#include <catch2/catch.hpp>

#include <thread>

#include <httplib.h>

#include "process_support.h"
#include "server/jobs/api_client.h"

using namespace locomod;

TEST_CASE("api client: an unreachable server and a bad URL are errors naming the URL", "[api_client]") {
  const std::string url = "http://127.0.0.1:" + std::to_string(test::free_port());
  try {
    ApiClient(url, "", 1).get("/jobs");
    FAIL("no error");
  } catch (const ApiError& e) {
    CHECK(e.status() == 0);
    CHECK(std::string(e.what()).find(url) != std::string::npos);
  }
  CHECK_THROWS_AS(ApiClient("not a url", ""), ApiError);
}

TEST_CASE("api client: a refusal carries the status, the message and every problem", "[api_client]") {
  httplib::Server server;
  server.Post("/jobs", [](const httplib::Request& req, httplib::Response& res) {
    res.status = req.get_header_value("Authorization") == "Bearer t" ? 400 : 401;
    res.set_content(R"({"error": "invalid job", "problems": ["field 'a': bad", "field 'b': worse"]})", "application/json");
  });
  server.Get("/ok", [](const httplib::Request&, httplib::Response& res) { res.set_content("{\"x\": 1}", "application/json"); });
  const int port = server.bind_to_any_port("127.0.0.1");
  std::thread t([&] { server.listen_after_bind(); });
  const std::string url = "http://127.0.0.1:" + std::to_string(port);
  CHECK(ApiClient(url, "").get("/ok")["x"] == 1);
  try {
    ApiClient(url, "t").post("/jobs", "{}");
    FAIL("no error");
  } catch (const ApiError& e) {
    CHECK(e.status() == 400);
    CHECK_THAT(e.what(), Catch::Contains("invalid job") && Catch::Contains("field 'a'") && Catch::Contains("field 'b'"));
  }
  try {
    ApiClient(url, "").post("/jobs", "{}");
  } catch (const ApiError& e) {
    CHECK(e.status() == 401);
  }
  server.stop();
  t.join();
}
