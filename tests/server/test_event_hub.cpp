#include <catch2/catch.hpp>

#include <thread>

#include "server/jobs/event_hub.h"

using namespace locomod;
using namespace std::chrono_literals;
using Wait = EventHub::Subscription::Wait;

TEST_CASE("event hub: every subscriber gets every event after it subscribed, in order", "[event_hub]") {
  EventHub hub;
  hub.publish("job", {{"before", true}});
  auto a = hub.subscribe(), b = hub.subscribe();
  CHECK(hub.subscribers() == 2);
  hub.publish("job", {{"n", 1}});
  hub.publish("iteration", {{"n", 2}});
  for (auto* s : {a.get(), b.get()}) {
    ServerEvent e;
    REQUIRE(s->next(e, 0ms) == Wait::event);
    CHECK(e.type == "job");
    CHECK(nlohmann::json::parse(e.data) == nlohmann::json{{"n", 1}});
    const uint64_t first = e.id;
    REQUIRE(s->next(e, 0ms) == Wait::event);
    CHECK(e.type == "iteration");
    CHECK(e.id == first + 1);
    CHECK(s->next(e, 0ms) == Wait::timeout);
  }
}

TEST_CASE("event hub: a waiting subscriber wakes when an event is published", "[event_hub]") {
  EventHub hub;
  auto s = hub.subscribe();
  // Whether the event comes before or during the wait, it must end it: a wait the publisher did
  // not wake would return `timeout` after the minute.
  std::thread publisher([&] { hub.publish("job", {{"id", "x"}}); });
  ServerEvent e;
  CHECK(s->next(e, 60000ms) == Wait::event);
  CHECK(e.type == "job");
  publisher.join();
}

TEST_CASE("event hub: a subscriber that falls behind is dropped, the others and the publisher go on", "[event_hub]") {
  EventHub hub(4);
  auto slow = hub.subscribe(), fast = hub.subscribe();
  ServerEvent e;
  // One thread publishes and reads: had publish() waited for the slow subscriber, this would
  // never end.
  for (int i = 0; i < 10; ++i) {
    hub.publish("iteration", {{"i", i}});
    REQUIRE(fast->next(e, 0ms) == Wait::event);
    CHECK(nlohmann::json::parse(e.data)["i"] == i);
  }
  CHECK(slow->next(e, 0ms) == Wait::closed);
  CHECK(slow->dropped());
  CHECK_FALSE(fast->dropped());
  CHECK(hub.subscribers() == 1);
}

TEST_CASE("event hub: close ends waits at once and refuses new subscribers, queued events still arrive", "[event_hub]") {
  EventHub hub;
  auto s = hub.subscribe();
  hub.publish("job", {{"last", true}});
  ServerEvent e;
  CHECK(s->next(e, 0ms) == Wait::event);
  // Before or during the wait, close must end it: a wait it did not wake returns `timeout`.
  std::thread closer([&] { hub.close(); });
  CHECK(s->next(e, 60000ms) == Wait::closed);
  closer.join();
  CHECK_FALSE(s->dropped());
  CHECK(hub.subscribe()->next(e, 0ms) == Wait::closed);
  hub.publish("job", {});  // after close: nothing to do, nothing thrown
}

TEST_CASE("event hub: a subscription unsubscribes when it goes, and may outlive the hub", "[event_hub]") {
  std::shared_ptr<EventHub::Subscription> kept;
  {
    EventHub hub;
    { auto gone = hub.subscribe(); }
    CHECK(hub.subscribers() == 0);
    kept = hub.subscribe();
  }
  ServerEvent e;
  CHECK(kept->next(e, 0ms) == Wait::closed);
}

TEST_CASE("event hub: data that is not UTF-8 is replaced, not thrown on", "[event_hub]") {
  EventHub hub;
  auto s = hub.subscribe();
  hub.publish("job", {{"error", std::string("caf\xe9")}});
  ServerEvent e;
  REQUIRE(s->next(e, 0ms) == Wait::event);
  CHECK(nlohmann::json::parse(e.data)["error"] == "caf\xef\xbf\xbd");
}
