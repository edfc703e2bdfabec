#include <catch2/catch.hpp>

#include <httplib.h>

#include <mutex>
#include <sstream>
#include <thread>

#include "raw_http_support.h"
#include "api_test_support.h"
#include "server/jobs/http_api.h"
#include "server/jobs/http_routes.h"
#include "server_test_support.h"

using namespace locomod;
using namespace std::chrono_literals;

namespace {

/// A service on a fake executor, slow enough to watch, feeding a hub that the API streams.
struct Fixture {
  explicit Fixture(const std::string& t = "")
      : token(t),
        dir("events"),
        service(test::job_options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>(20ms), job_events_for(hub)),
        api(services(service, hub), t) {
    REQUIRE(test::eventually([&] { return bool(httplib::Client("127.0.0.1", port).Get("/health", auth())); }));
  }
  static ApiServices services(JobService& jobs, EventHub& hub) {
    ApiServices s{jobs};
    s.events = &hub;
    return s;
  }
  httplib::Headers auth() const { return token.empty() ? httplib::Headers{} : httplib::Headers{{"Authorization", "Bearer " + token}}; }

  std::string token;
  test::TempDir dir;
  EventHub hub;
  JobService service;
  HttpApi api;
  test::Serving serving{api};
  int port = serving.port();
};

/// The events of one GET /events, read until `enough` says so (or the stream ends).
struct Reader {
  struct Event {
    std::string type;
    nlohmann::json data;
  };
  std::vector<Event> events;
  std::string content_type;
  int status = 0;

  /// Parses the complete "event:"/"data:" blocks of what came so far.
  void feed(const char* data, size_t n) {
    pending.append(data, n);
    for (size_t at; (at = pending.find("\n\n")) != std::string::npos;) {
      std::istringstream block(pending.substr(0, at));
      pending.erase(0, at + 2);
      Event e;
      for (std::string line; std::getline(block, line);) {
        if (line.rfind("event: ", 0) == 0) e.type = line.substr(7);
        if (line.rfind("data: ", 0) == 0) e.data = nlohmann::json::parse(line.substr(6));
      }
      if (!e.type.empty()) events.push_back(e);
    }
  }
  std::string pending;
};

}  // namespace

TEST_CASE("event routes: GET /events streams a job's status changes and its iterations with their terms", "[event_routes]") {
  Fixture f;
  Reader reader;
  std::mutex mutex;
  std::thread client([&] {
    httplib::Client c("127.0.0.1", f.port);
    c.set_read_timeout(10, 0);
    auto r = c.Get("/events", [&](const httplib::Response& res) {
      std::lock_guard<std::mutex> lock(mutex);
      reader.status = res.status;
      reader.content_type = res.get_header_value("Content-Type");
      return true;
    }, [&](const char* data, size_t n) {
      std::lock_guard<std::mutex> lock(mutex);
      reader.feed(data, n);
      // Enough once the job is done.
      for (const auto& e : reader.events)
        if (e.type == "job" && e.data["state"] == "done") return false;
      return true;
    });
  });
  REQUIRE(test::eventually([&] { return f.hub.subscribers() == 1; }));
  const std::string id =
      f.service.submit(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 3, "rollouts": 3, "seed": 2})"));
  client.join();

  std::lock_guard<std::mutex> lock(mutex);
  CHECK(reader.status == 200);
  CHECK(reader.content_type == "text/event-stream");
  std::vector<std::string> states;
  std::vector<nlohmann::json> points;
  for (const auto& e : reader.events) {
    if (e.type == "job") {
      CHECK(e.data["id"] == id);
      if (states.empty() || states.back() != e.data["state"]) states.push_back(e.data["state"]);
    } else if (e.type == "iteration") {
      CHECK(e.data["job"] == id);
      points.push_back(e.data["point"]);
    }
  }
  CHECK(states == std::vector<std::string>{"queued", "running", "done"});
  const nlohmann::json curve = f.service.curve(id);
  REQUIRE(points.size() == 3);
  for (size_t i = 0; i < points.size(); ++i) CHECK(points[i] == curve[i]);
  CHECK(points[0]["terms"].contains("cost"));
}

TEST_CASE("event routes: a deleted job is announced", "[event_routes]") {
  Fixture f;
  auto s = f.hub.subscribe();
  const std::string id =
      f.service.submit(nlohmann::json::parse(R"({"behaviour": "base", "iterations": 2, "rollouts": 3})"));
  REQUIRE(f.service.remove(id));
  ServerEvent e;
  bool deleted = false;
  while (!deleted && s->next(e, 2000ms) == EventHub::Subscription::Wait::event) {
    const nlohmann::json data = nlohmann::json::parse(e.data);
    deleted = e.type == "job" && data.value("deleted", false) && data["id"] == id;
  }
  CHECK(deleted);
}

TEST_CASE("event routes: the stream needs the token, and open streams do not hold up a stop", "[event_routes]") {
  auto f = std::make_unique<Fixture>("t0ken");
  CHECK(httplib::Client("127.0.0.1", f->port).Get("/events")->status == 401);
  std::vector<std::thread> clients;
  for (int i = 0; i < 3; ++i)
    clients.emplace_back([port = f->port] {
      httplib::Client c("127.0.0.1", port);
      c.set_read_timeout(30, 0);
      c.Get("/events", {{"Authorization", "Bearer t0ken"}}, [](const char*, size_t) { return true; });
    });
  REQUIRE(test::eventually([&] { return f->hub.subscribers() == 3; }));
  f.reset();  // stops the API and joins its thread with three streams open: held up, it never returns
  for (std::thread& t : clients) t.join();
}

TEST_CASE("event routes: an event is one id, event and data line and a blank line", "[event_routes]") {
  ServerEvent e;
  e.id = 7;
  e.type = "job";
  e.data = R"({"id":"x"})";
  CHECK(sse_message(e) == "id: 7\nevent: job\ndata: {\"id\":\"x\"}\n\n");
}

TEST_CASE("event routes: a silent stream gets a heartbeat comment", "[event_routes]") {
  EventHub hub;
  httplib::Server server;
  http::add_event_routes(server, hub, 200ms);
  const int port = server.bind_to_any_port("127.0.0.1");
  std::thread serving([&] { server.listen_after_bind(); });
  std::string got;
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(30, 0);  // the heartbeat is due after 200 ms; without one the read gives up
  c.Get("/events", [&](const char* data, size_t n) {
    got.append(data, n);
    return got.find(": heartbeat\n\n") == std::string::npos;
  });
  CHECK(got.find(": heartbeat\n\n") != std::string::npos);
  server.stop();
  serving.join();
}

TEST_CASE("event routes: a client that stops reading is dropped, publishing never waits for it", "[event_routes]") {
  Fixture f;
  test::RawConnection stalled(f.port);
  REQUIRE(stalled.send("GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"));
  REQUIRE(test::eventually([&] { return f.hub.subscribers() == 1; }));
  // 40 MB of events, far more than the socket buffers and the client's queue hold.
  const nlohmann::json big = {{"padding", std::string(20000, 'x')}};
  for (int i = 0; i < 2000; ++i) f.hub.publish("job", big);  // a publish that waited for it would never end
  CHECK(f.hub.subscribers() == 0);
  // Its connection thread is freed once the write to it times out; others are served meanwhile.
  httplib::Client c("127.0.0.1", f.port);
  CHECK(c.Get("/health")->status == 200);
}
