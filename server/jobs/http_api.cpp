#include "server/jobs/http_api.h"

#include <sys/socket.h>

#include <httplib.h>
#include <spdlog/spdlog.h>

#include "core/json_intake.h"
#include "server/jobs/http_routes.h"
#include "server/jobs/http_support.h"

namespace locomod {

namespace {

// httplib's timeouts bound each read and the wait for a connection's next request, not a request
// as a whole: a client that stalls holds a connection thread until they pass (5 s each by default).
constexpr time_t kReadTimeoutSeconds = 3;
constexpr time_t kKeepAliveSeconds = 2;
// httplib's default is 8 threads here, which 8 stalled clients take; with this many a few dozen
// leave plenty for everyone else.
constexpr size_t kConnectionThreads = 256;

/// Timeouts and connection threads for clients that stall or hold connections open.
void set_limits(httplib::Server& s) {
  s.set_payload_max_length(http::kMaxBody);
  s.set_read_timeout(kReadTimeoutSeconds);
  s.set_keep_alive_timeout(kKeepAliveSeconds);
  s.new_task_queue = [] { return new httplib::ThreadPool(kConnectionThreads); };
}

/// Constant time in the token's length, so that response timing does not reveal a prefix.
bool same_token(const std::string& given, const std::string& token) {
  unsigned char diff = given.size() != token.size();
  for (size_t i = 0; i < token.size(); ++i) diff |= token[i] ^ (i < given.size() ? given[i] : 0);
  return diff == 0;
}

}  // namespace

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

/// httplib 0.11.4 listens with a backlog of 5: while its accept loop catches up with a burst of
/// connections, the next client's SYN is dropped and sent again only a second later.
class HttpApi::Server : public httplib::Server {
 public:
  /// Enlarges the queue of the bound socket; listening again on it changes nothing else.
  void widen_backlog() { ::listen(svr_sock_, SOMAXCONN); }
};

HttpApi::HttpApi(ApiServices services, std::string token)
    : services_(std::move(services)), token_(std::move(token)), server_(std::make_unique<Server>()) {
  set_limits(*server_);
  routes();
}

HttpApi::~HttpApi() = default;

int HttpApi::bind(const std::string& host, int port) {
  if (token_.empty() && !is_loopback(host))
    throw std::runtime_error("refusing to listen on " + host +
                             " without a token: pass --token or set LOCOMOD_TOKEN, or listen on 127.0.0.1");
  const int bound = port == 0 ? server_->bind_to_any_port(host) : (server_->bind_to_port(host, port) ? port : -1);
  if (bound <= 0) throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port));
  server_->widen_backlog();
  return bound;
}

void HttpApi::serve() { server_->listen_after_bind(); }
void HttpApi::stop() { server_->stop(); }

void HttpApi::routes() {
  httplib::Server& s = *server_;
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    // The page at GET / holds no data and no secret: it asks its user for the token and sends it
    // with every request it makes. A browser cannot send a bearer header when it opens a URL,
    // so the page must load without one; everything else stays behind the token.
    const bool page = (req.method == "GET" || req.method == "HEAD") && req.path == "/";
    if (!page && !token_.empty() && !same_token(req.get_header_value("Authorization"), "Bearer " + token_)) {
      res.set_header("WWW-Authenticate", "Bearer");
      http::error(res, 401, "missing or wrong bearer token");
      return httplib::Server::HandlerResponse::Handled;
    }
    // httplib reads the body of a PUT, PATCH or PRI whole before it looks for a route, and none
    // has one: refuse them before their body is read.
    if (req.method != "GET" && req.method != "HEAD" && req.method != "POST" && req.method != "DELETE") {
      res.set_header("Allow", "GET, HEAD, POST, DELETE");
      http::error(res, 405, "method not allowed");
      return httplib::Server::HandlerResponse::Handled;
    }
    // httplib reads "-1" or "1e9" as a huge length and waits for a body that never comes.
    if (req.has_header("Content-Length")) {
      const std::string length = req.get_header_value("Content-Length");
      if (length.empty() || length.size() > 18 || length.find_first_not_of("0123456789") != std::string::npos ||
          req.get_header_value_count("Content-Length") > 1) {
        http::error(res, 400, "Content-Length is not one byte count");
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    // Every answer (a JSON document, a report page, the dashboard, an event stream) is whole or
    // useless. httplib would cut it to each range listed (a 4 kB header made 25 MB of multipart
    // from /plugins) or answer 416 without a body; a server may ignore Range (RFC 9110 14.2). The
    // Request behind the const is httplib's own.
    const_cast<httplib::Request&>(req).ranges.clear();
    return httplib::Server::HandlerResponse::Unhandled;
  });
  s.set_exception_handler([](const httplib::Request& req, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown error";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    spdlog::error("{} {}: {}", req.method, printable(req.path, 200), what);
    // The details (file names, SQL) belong in the log: they tell a client nothing it can act on.
    http::error(res, 500, "internal error");
  });
  // Fills in a message for the statuses httplib answers itself (404 no route, 413 too large).
  s.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;
    if (res.status == 404) http::error(res, 404, "no such route");
    else if (res.status == 413) http::too_large(res);
    else http::error(res, res.status, "HTTP error " + std::to_string(res.status));
  });

  http::add_dashboard_routes(s);
  http::add_job_routes(s, services_.jobs);
  if (services_.evals) http::add_eval_routes(s, *services_.evals);
  if (services_.campaigns) http::add_campaign_routes(s, *services_.campaigns);
  if (services_.events) http::add_event_routes(s, *services_.events);
  http::add_worker_routes(s, services_.jobs, services_.worker_heartbeats);
  s.Post(".*", [](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& read) {
    if (http::read_body(req, read, res)) http::error(res, 404, "no such route");
  });
}

}  // namespace locomod
