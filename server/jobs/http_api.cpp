#include "server/jobs/http_api.h"

#include <httplib.h>
#include <spdlog/spdlog.h>

#include "core/json_intake.h"
#include "server/jobs/http_routes.h"
#include "server/jobs/http_support.h"

namespace locomod {

namespace {

/// Constant time in the token's length, so that response timing does not reveal a prefix.
bool same_token(const std::string& given, const std::string& token) {
  unsigned char diff = given.size() != token.size();
  for (size_t i = 0; i < token.size(); ++i) diff |= token[i] ^ (i < given.size() ? given[i] : 0);
  return diff == 0;
}

/// A refusal before routing: the connection closes after it, since the body (if any) is unread.
httplib::Server::HandlerResponse refuse(httplib::Response& res, int status, const std::string& message) {
  http::error(res, status, message);
  res.set_header("Connection", "close");
  return httplib::Server::HandlerResponse::Handled;
}

/// The gate every request passes before its route: host, token, method, origin, a sane length.
/// Answers the refusal (Handled) or lets the request on (Unhandled).
httplib::Server::HandlerResponse screen(const httplib::Request& req, httplib::Response& res, const std::string& token,
                                        const RequestOriginCheck& origins) {
  // The page at GET / holds no data and no secret: it asks its user for the token and sends it
  // with every request it makes. A browser cannot send a bearer header when it opens a URL,
  // so the page must load without one; everything else stays behind the token.
  const bool page = (req.method == "GET" || req.method == "HEAD") && req.path == "/";
  // Host first: a page that rebinds its name to this server learns nothing, not even whether
  // a token is needed.
  if (const std::optional<Refusal> r = origins.check_host(req)) return refuse(res, r->status, r->message);
  if (!page && !token.empty() && !same_token(req.get_header_value("Authorization"), "Bearer " + token)) {
    res.set_header("WWW-Authenticate", "Bearer");
    return refuse(res, 401, "missing or wrong bearer token");
  }
  // httplib reads the body of a PUT, PATCH or PRI whole before it looks for a route, and only
  // PATCH /jobs/{id} has one (which reads its body itself): refuse the rest before their body is read.
  const bool patch_job = req.method == "PATCH" && req.path.rfind("/jobs/", 0) == 0 &&
                         req.path.find('/', 6) == std::string::npos && req.path.size() > 6;
  if (req.method != "GET" && req.method != "HEAD" && req.method != "POST" && req.method != "DELETE" && !patch_job) {
    res.set_header("Allow", "GET, HEAD, POST, DELETE");
    return refuse(res, 405, "method not allowed");
  }
  if (const std::optional<Refusal> r = origins.check_change(req)) return refuse(res, r->status, r->message);
  // httplib reads "-1" or "1e9" as a huge length and waits for a body that never comes.
  if (req.has_header("Content-Length")) {
    const std::string length = req.get_header_value("Content-Length");
    if (length.empty() || length.size() > 18 || length.find_first_not_of("0123456789") != std::string::npos ||
        req.get_header_value_count("Content-Length") > 1)
      return refuse(res, 400, "Content-Length is not one byte count");
  }
  // Every answer (a JSON document, a report page, the dashboard, an event stream) is whole or
  // useless. httplib would cut it to each range listed (a 4 kB header made 25 MB of multipart
  // from /plugins) or answer 416 without a body; a server may ignore Range (RFC 9110 14.2). The
  // Request behind the const is httplib's own.
  const_cast<httplib::Request&>(req).ranges.clear();
  return httplib::Server::HandlerResponse::Unhandled;
}

}  // namespace

/// httplib's request handling without its own listening and connection threads: the front
/// (connection_front.h) owns the connections and hands over one whose request head has arrived.
class HttpApi::Server : public httplib::Server {
 public:
  bool serve_one(httplib::Stream& stream, bool close, bool& closed) {
    return process_request(stream, close, closed, {});
  }
  /// httplib's content providers (the event streams) run while its socket is valid and end
  /// when it is not: this tells them whether the server is serving.
  void set_serving(int listener) { svr_sock_ = listener; }
};

HttpApi::HttpApi(ApiServices services, std::string token, HttpOptions options)
    : services_(std::move(services)),
      token_(std::move(token)),
      origins_(std::move(options.allowed_hosts)),
      server_(std::make_unique<Server>()) {
  server_->set_payload_max_length(http::kMaxBody);
  front_ = std::make_unique<ConnectionFront>(
      options.connections,
      [this](httplib::Stream& stream, bool close, bool& closed) { return server_->serve_one(stream, close, closed); },
      [this](const RequestHead& head) {
        return services_.events && (head.method == "GET" || head.method == "HEAD") && head.path == "/events";
      });
  routes();
}

HttpApi::~HttpApi() { server_->set_serving(INVALID_SOCKET); }

int HttpApi::bind(const std::string& host, int port) {
  if (token_.empty() && !is_loopback(host))
    throw std::runtime_error("refusing to listen on " + host +
                             " without a token: pass --token or set LOCOMOD_TOKEN, or listen on 127.0.0.1");
  const int bound = front_->bind(host, port);
  // Clients that reach the server at the address it listens on may name it.
  if (host != "0.0.0.0" && host != "::" && !host.empty()) origins_.allow(host);
  return bound;
}

void HttpApi::serve() {
  server_->set_serving(front_->listener());
  front_->run();
  server_->set_serving(INVALID_SOCKET);
}

void HttpApi::stop() {
  server_->set_serving(INVALID_SOCKET);
  front_->stop();
}

void HttpApi::routes() {
  httplib::Server& s = *server_;
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    return screen(req, res, token_, origins_);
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
