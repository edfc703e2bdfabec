// The connection front through the whole API: clients that wait (idle, slow, streaming) must
// not keep GET /health from a fresh client unanswered (issue 28, finding 3).
#include <catch2/catch.hpp>

#include <memory>
#include <vector>

#include <httplib.h>

#include "api_test_support.h"
#include "raw_http_support.h"
#include "server/jobs/event_hub.h"
#include "server/jobs/http_api.h"
#include "server/jobs/http_routes.h"
#include "server_test_support.h"

using namespace locomod;
using namespace std::chrono_literals;

namespace {

/// An API with an event hub on a free loopback port, with the given limits and token.
struct Fixture {
  explicit Fixture(ConnectionLimits limits = {}, const std::string& token = "")
      : dir("front"),
        service(test::job_options(dir.path()), test::plugins(), std::make_shared<test::FakeExecutor>()),
        api(services(), token, HttpOptions{limits, {}}) {}
  ApiServices services() {
    ApiServices s{service};
    s.events = &hub;
    return s;
  }
  /// GET /health from a new connection: its status, 0 without an answer within 20 s.
  int health(const std::string& token = "", const std::string& source = "") {
    test::RawConnection c(port, 10s, source);
    const std::string auth = token.empty() ? "" : "Authorization: Bearer " + token + "\r\n";
    c.send("GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n" + auth + "\r\n");
    return c.read_answer(20s).status;
  }

  test::TempDir dir;
  JobService service;
  EventHub hub;
  HttpApi api;
  test::Serving serving{api};
  int port = serving.port();
};

using Connections = std::vector<std::unique_ptr<test::RawConnection>>;

/// `n` connections that each send `bytes` and then wait.
Connections open_sending(int port, int n, const std::string& bytes, const std::string& source = "") {
  Connections out;
  for (int i = 0; i < n; ++i) {
    out.push_back(std::make_unique<test::RawConnection>(port, 10s, source));
    out.back()->send(bytes);
  }
  return out;
}

const std::string kEvents = "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
const std::string kHealth = "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";

}  // namespace

TEST_CASE("connections: 260 streams, 260 idle and 270 slow clients leave /health answering", "[connection_front]") {
  // Each group alone held all of the 256 connection threads httplib had.
  // From three other addresses, so that no per-client limit comes into play.
  Fixture f;
  Connections streams = open_sending(f.port, 260, kEvents, "127.0.0.2");
  Connections idle;
  for (int i = 0; i < 260; ++i) {  // keep-alive connections that have had their answer
    idle.push_back(std::make_unique<test::RawConnection>(f.port, 10s, "127.0.0.3"));
    idle.back()->send(kHealth);
    REQUIRE(idle.back()->read_answer(20s).status == 200);
  }
  Connections slow = open_sending(f.port, 270, "GET /health HTTP/1.1\r\nHo", "127.0.0.4");
  REQUIRE(test::eventually([&] { return f.hub.subscribers() == ConnectionLimits{}.max_event_streams; }));
  CHECK(f.health() == 200);
  // Streams past the limit were told to come back later.
  int refused = 0;
  for (auto& s : streams) {
    const test::RawAnswer a = s->read_answer(50ms);
    if (a.status == 503) {
      CHECK(a.headers.find("Retry-After: ") != std::string::npos);
      ++refused;
    }
  }
  CHECK(refused == 260 - int(ConnectionLimits{}.max_event_streams));
  // Once the streams close, their places are free again.
  streams.clear();
  REQUIRE(test::eventually([&] { return f.hub.subscribers() == 0; }));
  test::RawConnection again(f.port);
  again.send(kEvents);
  REQUIRE(test::eventually([&] { return f.hub.subscribers() == 1; }));
}

TEST_CASE("connections: against a token, 300 clients without it holding heads open do not block it", "[connection_front]") {
  Fixture f({}, "s3cret");
  Connections slow = open_sending(f.port, 300, "GET /jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Pad: aaaa", "127.0.0.2");
  Connections unsent = open_sending(f.port, 300, "", "127.0.0.3");
  CHECK(f.health() == 401);
  CHECK(f.health("s3cret") == 200);
  // A head without the token is answered as soon as it is complete, its body never read.
  test::RawConnection c(f.port);
  c.send("POST /jobs HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: 900000\r\n\r\n");
  const test::RawAnswer a = c.read_answer(20s);
  CHECK(a.status == 401);
  CHECK(c.closed_by_server(20s));
}

TEST_CASE("connections: a head that trickles in is cut at the header deadline, not kept by each byte", "[connection_front]") {
  ConnectionLimits limits;
  limits.header_timeout = 1s;
  Fixture f(limits);
  test::RawConnection c(f.port);
  const std::string head = "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: " + std::string(200, 'a');
  // One byte each 100 ms: each arrives well within any per-read timeout; the head would take 20 s.
  test::RawAnswer a;
  for (size_t i = 0; i < head.size() && a.status == 0; ++i) {
    if (!c.send(head.substr(i, 1))) break;
    a = c.read_answer(100ms);
  }
  CHECK(a.status == 408);
  CHECK(c.closed_by_server(5s));
  CHECK(f.health() == 200);
}

TEST_CASE("connections: one address cannot hold more than its share", "[connection_front]") {
  ConnectionLimits limits;
  limits.max_connections_per_client = 8;
  limits.max_event_streams = 8;
  Fixture f(limits);
  SECTION("idle connections make room for a new one, oldest first") {
    Connections idle = open_sending(f.port, 8, "");
    CHECK(f.health() == 200);
    CHECK(idle.front()->closed_by_server(5s));
  }
  SECTION("when all are busy a new one gets 503, another address is served") {
    Connections streams = open_sending(f.port, 8, kEvents);
    REQUIRE(test::eventually([&] { return f.hub.subscribers() == 8; }));
    test::RawConnection extra(f.port);
    const test::RawAnswer a = extra.read_answer(20s);
    CHECK(a.status == 503);
    CHECK(a.headers.find("Retry-After: ") != std::string::npos);
    CHECK(f.health("", "127.0.0.2") == 200);
  }
}

TEST_CASE("connections: near the connection limit every answer closes its connection", "[connection_front]") {
  ConnectionLimits limits;
  limits.max_connections = 16;
  Fixture f(limits);
  Connections idle = open_sending(f.port, 12, "", "127.0.0.3");
  REQUIRE(test::eventually([&] {
    test::RawConnection c(f.port);
    c.send(kHealth);
    const test::RawAnswer a = c.read_answer(20s);
    return a.status == 200 && a.headers.find("Connection: close") != std::string::npos;
  }));
  idle.clear();
  // With the pressure gone, connections are kept alive again.
  REQUIRE(test::eventually([&] {
    test::RawConnection c(f.port);
    c.send(kHealth);
    const test::RawAnswer a = c.read_answer(20s);
    return a.status == 200 && a.headers.find("Connection: close") == std::string::npos;
  }));
}

TEST_CASE("connections: pipelined requests are answered in order on one connection", "[connection_front]") {
  Fixture f;
  test::RawConnection c(f.port);
  c.send(kHealth + "GET /no/such HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n" + kHealth);
  CHECK(c.read_answer(20s).status == 200);
  CHECK(c.read_answer(20s).status == 404);
  CHECK(c.read_answer(20s).status == 200);
}
