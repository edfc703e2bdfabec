// The job server's connections, bounded the way nginx bounds them: one thread waits on every
// connection that has no complete request head yet (fresh, slow or idle between requests), so
// that waiting clients cost a socket, not a thread; only a request whose head has arrived is
// handed to a worker thread, which runs it through httplib and hands the connection back.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include <httplib.h>

namespace locomod {

/// The limits of `locomod serve`'s connections (docs/server.md, "Connections").
struct ConnectionLimits {
  /// A request's line and headers must all arrive within this of its first byte (of the
  /// connection's opening for a first request), else 408 and close: nginx's client_header_timeout.
  std::chrono::milliseconds header_timeout = std::chrono::seconds(10);
  /// An idle connection between requests is closed after this.
  std::chrono::milliseconds keep_alive_timeout = std::chrono::seconds(5);
  /// Each read of a body waits at most this; a whole body at most `body_timeout`.
  std::chrono::milliseconds read_timeout = std::chrono::seconds(3);
  std::chrono::milliseconds body_timeout = std::chrono::seconds(60);
  std::chrono::milliseconds write_timeout = std::chrono::seconds(5);
  /// Open connections in all (also bounded by the open-file limit) and from one address. At a
  /// limit the longest-waiting connection without a request in progress (idle first) is closed
  /// to make room; when there is none the new one gets 503. From 3/4 of `max_connections` on,
  /// every answer closes its connection.
  size_t max_connections = 4096;
  size_t max_connections_per_client = 512;
  /// Event streams open at once, each on a thread of its own; beyond, 503 with Retry-After.
  size_t max_event_streams = 128;
  /// Threads that run requests (handlers that do not stream).
  size_t request_threads = 16;
};

/// A request head as the front sees it, enough to tell a stream from a request.
struct RequestHead {
  std::string method;
  std::string path;  // without the query
};

/// Accepts connections on a bound socket and runs their requests (see the top of this file).
class ConnectionFront {
 public:
  /// Runs one request from `stream`; `close` asks for "Connection: close"; returns false, or
  /// sets `closed`, when the connection must close after it.
  using Serve = std::function<bool(httplib::Stream& stream, bool close, bool& closed)>;
  using IsStream = std::function<bool(const RequestHead&)>;

  ConnectionFront(ConnectionLimits limits, Serve serve, IsStream is_stream);
  ~ConnectionFront();
  ConnectionFront(const ConnectionFront&) = delete;
  ConnectionFront& operator=(const ConnectionFront&) = delete;

  /// Binds and listens on host:port (0: a free port); returns the port or throws runtime_error.
  int bind(const std::string& host, int port);
  /// The listening socket, or -1.
  int listener() const;
  /// Serves until stop(); returns at once if stop() came first.
  void run();
  /// Thread-safe; run() returns after its running requests end.
  void stop();
  /// The connection limit in force: max_connections, lowered to fit the open-file limit.
  size_t max_connections() const;

 private:
  class Loop;
  std::unique_ptr<Loop> loop_;
};

}  // namespace locomod
