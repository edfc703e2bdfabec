// GET /events: the hub's events as Server-Sent Events, and the job events that feed it.
#include <chrono>
#include <memory>

#include "server/jobs/http_routes.h"

namespace locomod {

namespace {

using Clock = std::chrono::steady_clock;

// How long one call of the content provider waits for an event: httplib checks between calls
// whether the server is stopping, so this bounds how long an open stream delays a stop.
constexpr auto kWaitSlice = std::chrono::milliseconds(250);

/// What one client's stream has written, shared by the provider's calls.
struct Stream {
  std::shared_ptr<EventHub::Subscription> subscription;
  Clock::time_point last_write = Clock::now();
  bool greeted = false;
};

bool send_text(httplib::DataSink& sink, Stream& stream, const std::string& text) {
  stream.last_write = Clock::now();
  return sink.write(text.data(), text.size());
}

}  // namespace

std::string sse_message(const ServerEvent& e) {
  return "id: " + std::to_string(e.id) + "\nevent: " + e.type + "\ndata: " + e.data + "\n\n";
}

JobEvents job_events_for(EventHub& hub) {
  JobEvents events;
  events.changed = [&hub](const JobSummary& job) { hub.publish("job", to_json(job)); };
  events.iteration = [&hub](const std::string& id, const nlohmann::json& point) {
    hub.publish("iteration", {{"job", id}, {"point", point}});
  };
  events.removed = [&hub](const std::string& id) { hub.publish("job", {{"id", id}, {"deleted", true}}); };
  events.logged = [&hub](const std::string& id, const JobLogLine& line) {
    hub.publish("log", {{"job", id}, {"line", to_json(line)}});
  };
  return events;
}

namespace http {

void add_event_routes(httplib::Server& s, EventHub& hub, std::chrono::milliseconds heartbeat) {
  s.Get("/events", [&hub, heartbeat](const httplib::Request&, httplib::Response& res) {
    auto stream = std::make_shared<Stream>();
    stream->subscription = hub.subscribe();
    res.set_header("Cache-Control", "no-store");
    // A stream is its connection's last answer: once it ends (the server stopping, say) the
    // connection closes instead of waiting out the keep-alive time for a next request.
    res.set_header("Connection", "close");
    res.set_chunked_content_provider("text/event-stream", [stream, heartbeat](size_t, httplib::DataSink& sink) {
      // A first line at once, so that the client sees the stream open before any event.
      if (!stream->greeted) {
        stream->greeted = true;
        return send_text(sink, *stream, ": locomod events\nretry: 2000\n\n");
      }
      ServerEvent event;
      switch (stream->subscription->next(event, kWaitSlice)) {
        case EventHub::Subscription::Wait::event:
          return send_text(sink, *stream, sse_message(event));
        case EventHub::Subscription::Wait::closed:
          // Dropped for falling behind, or the hub closed: the client reconnects and reloads.
          sink.done();
          return true;
        case EventHub::Subscription::Wait::timeout:
          break;
      }
      // A client that has gone frees its stream now, not at the next heartbeat's failed write.
      if (!sink.is_writable()) return false;
      if (Clock::now() - stream->last_write < heartbeat) return true;
      return send_text(sink, *stream, ": heartbeat\n\n");
    });
  });
}

}  // namespace http
}  // namespace locomod
