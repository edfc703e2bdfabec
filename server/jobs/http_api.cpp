#include "server/jobs/http_api.h"

#include <sys/socket.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>

#include <httplib.h>
#include <spdlog/spdlog.h>

#include "core/json_intake.h"
#include "core/plugin_json.h"

namespace locomod {

namespace {

constexpr size_t kMaxBody = 1 << 20;  // a job file with inline paths is a few kB
// Past kMaxBody a body is still read and thrown away, so that the connection stays in step for
// its next request, but only this far: a client sending more is not worth the time.
constexpr size_t kMaxDrain = 64 << 20;
// httplib's timeouts bound each read and the wait for a connection's next request, not a request
// as a whole: a client that stalls holds a connection thread until they pass (5 s each by default).
constexpr time_t kReadTimeoutSeconds = 3;
constexpr time_t kKeepAliveSeconds = 2;
// httplib's default is 8 threads here, which 8 stalled clients take; with this many a few dozen
// leave plenty for everyone else.
constexpr size_t kConnectionThreads = 256;

void reply(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  // Strings in an answer may hold bytes nobody checked (a worker's error message); replacing
  // invalid UTF-8 rather than throwing keeps every answer valid JSON.
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", "application/json");
}

void error(httplib::Response& res, int status, const std::string& message) {
  reply(res, status, {{"error", message}});
}

void too_large(httplib::Response& res) {
  error(res, 413, "request body larger than " + std::to_string(kMaxBody) + " bytes");
}

/// The body, at most kMaxBody bytes as delivered (after any decompression; a multipart upload
/// gives its parts' contents), or nothing after a 413 or 400. httplib holds only a Content-Length
/// to payload_max_length: it would read a chunked, unsized or compressed body whole.
std::optional<std::string> read_body(const httplib::Request& req, const httplib::ContentReader& read,
                                     httplib::Response& res) {
  // A request without either framing has no body (RFC 9112, 6.3); httplib would wait for the
  // client to close instead.
  if (!req.has_header("Content-Length") && !req.has_header("Transfer-Encoding")) return std::string();
  std::string body;
  size_t seen = 0;
  const auto keep = [&](const char* data, size_t n) {
    seen += n;
    if (seen <= kMaxBody) body.append(data, n);
    return seen <= kMaxDrain;
  };
  const bool complete =
      req.is_multipart_form_data() ? read([](const httplib::MultipartFormData&) { return true; }, keep) : read(keep);
  if (seen > kMaxBody || res.status == 413) {  // 413: httplib refused the Content-Length
    too_large(res);
    return std::nullopt;
  }
  if (!complete) {
    error(res, 400, "request body could not be read");
    return std::nullopt;
  }
  return body;
}

/// Timeouts and connection threads for clients that stall or hold connections open.
void set_limits(httplib::Server& s) {
  s.set_payload_max_length(kMaxBody);
  s.set_read_timeout(kReadTimeoutSeconds);
  s.set_keep_alive_timeout(kKeepAliveSeconds);
  s.new_task_queue = [] { return new httplib::ThreadPool(kConnectionThreads); };
}

void no_job(httplib::Response& res, const std::string& id) { error(res, 404, "no job '" + id + "'"); }

/// The job id in the path, or nothing after a 404. A segment that no job id can be is answered
/// without being echoed: it holds whatever bytes the client chose.
std::optional<std::string> job_id(const httplib::Request& req, httplib::Response& res) {
  const std::string id = req.matches[1];
  if (is_job_id(id)) return id;
  error(res, 404, "no such job: job ids are 16 hex digits");
  return std::nullopt;
}

/// Constant time in the token's length, so that response timing does not reveal a prefix.
bool same_token(const std::string& given, const std::string& token) {
  unsigned char diff = given.size() != token.size();
  for (size_t i = 0; i < token.size(); ++i) diff |= token[i] ^ (i < given.size() ? given[i] : 0);
  return diff == 0;
}

nlohmann::json optional(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(); }

}  // namespace

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

nlohmann::json to_json(const JobSummary& j) {
  nlohmann::json time_left;
  if (is_final(j.status)) time_left = 0.0;
  else if (j.seconds_per_iteration > 0) time_left = j.seconds_per_iteration * (j.iterations - j.iteration);
  return {{"id", j.id},
          {"name", j.name},
          {"behaviour", j.behaviour},
          {"state", to_string(j.status)},
          {"error", j.error},
          {"iteration", j.iteration},
          {"iterations", j.iterations},
          {"sigma", optional(j.sigma)},
          {"mean_reward", optional(j.mean_reward)},
          {"best_mean_reward", optional(j.best_mean_reward)},
          {"best_max_reward", optional(j.best_max_reward)},
          {"seconds_per_iteration", j.seconds_per_iteration},
          {"time_left_s", time_left},
          {"created", j.created},
          {"updated", j.updated}};
}

/// httplib 0.11.4 listens with a backlog of 5: while its accept loop catches up with a burst of
/// connections, the next client's SYN is dropped and sent again only a second later.
class HttpApi::Server : public httplib::Server {
 public:
  /// Enlarges the queue of the bound socket; listening again on it changes nothing else.
  void widen_backlog() { ::listen(svr_sock_, SOMAXCONN); }
};

HttpApi::HttpApi(JobService& service, std::string token)
    : service_(service), token_(std::move(token)), server_(std::make_unique<Server>()) {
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
    if (!token_.empty() && !same_token(req.get_header_value("Authorization"), "Bearer " + token_)) {
      res.set_header("WWW-Authenticate", "Bearer");
      error(res, 401, "missing or wrong bearer token");
      return httplib::Server::HandlerResponse::Handled;
    }
    // httplib reads the body of a PUT, PATCH or PRI whole before it looks for a route, and none
    // has one: refuse them before their body is read.
    if (req.method != "GET" && req.method != "HEAD" && req.method != "POST" && req.method != "DELETE") {
      res.set_header("Allow", "GET, HEAD, POST, DELETE");
      error(res, 405, "method not allowed");
      return httplib::Server::HandlerResponse::Handled;
    }
    // httplib reads "-1" or "1e9" as a huge length and waits for a body that never comes.
    if (req.has_header("Content-Length")) {
      const std::string length = req.get_header_value("Content-Length");
      if (length.empty() || length.size() > 18 || length.find_first_not_of("0123456789") != std::string::npos ||
          req.get_header_value_count("Content-Length") > 1) {
        error(res, 400, "Content-Length is not one byte count");
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    // Every answer is a small JSON document, whole or useless. httplib would cut it to each range
    // listed (a 4 kB header made 25 MB of multipart from /plugins) or answer 416 without a body;
    // a server may ignore Range (RFC 9110 14.2). The Request behind the const is httplib's own.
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
    error(res, 500, "internal error");
  });
  // Fills in a message for the statuses httplib answers itself (404 no route, 413 too large).
  s.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;
    if (res.status == 404) error(res, 404, "no such route");
    else if (res.status == 413) too_large(res);
    else error(res, res.status, "HTTP error " + std::to_string(res.status));
  });

  s.Get("/health", [this](const httplib::Request&, httplib::Response& res) {
    reply(res, 200, {{"status", "ok"}, {"version", LOCOMOD_VERSION}, {"workers", service_.executor().workers()}});
  });
  s.Get("/plugins", [this](const httplib::Request&, httplib::Response& res) {
    reply(res, 200, describe_registry(service_.plugins()));
  });
  // Every POST route takes a ContentReader: httplib calls those before it reads a body itself.
  s.Post("/jobs", [this](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& read) {
    const std::optional<std::string> text = read_body(req, read, res);
    if (!text) return;
    nlohmann::json body;
    try {
      body = parse_json_text(*text, "request body", {kMaxBody, JsonLimits{}.max_depth});
    } catch (const std::runtime_error& e) {
      return error(res, 400, e.what());
    }
    try {
      reply(res, 201, {{"id", service_.submit(body)}});
    } catch (const JobError& e) {
      reply(res, 400, {{"error", "invalid job"}, {"problems", e.problems()}});
    }
  });
  s.Get("/jobs", [this](const httplib::Request&, httplib::Response& res) {
    nlohmann::json jobs = nlohmann::json::array();
    for (const JobSummary& j : service_.list()) jobs.push_back(to_json(j));
    reply(res, 200, {{"jobs", jobs}});
  });
  s.Get("/jobs/([^/]+)", [this](const httplib::Request& req, httplib::Response& res) {
    const auto id = job_id(req, res);
    if (!id) return;
    const auto job = service_.get(*id);
    if (!job) return no_job(res, *id);
    reply(res, 200, to_json(*job));
  });
  s.Get("/jobs/([^/]+)/curve", [this](const httplib::Request& req, httplib::Response& res) {
    const auto id = job_id(req, res);
    if (!id) return;
    if (!service_.get(*id)) return no_job(res, *id);
    reply(res, 200, {{"id", *id}, {"curve", service_.curve(*id)}});
  });
  s.Get("/jobs/([^/]+)/weights/([^/]+)", [this](const httplib::Request& req, httplib::Response& res) {
    const auto id = job_id(req, res);
    if (!id) return;
    const std::string kind = req.matches[2];
    if (kind != "latest" && kind != "best_mean" && kind != "best_max")
      return error(res, 404, "no such weight set (known: latest, best_mean, best_max)");
    if (!service_.get(*id)) return no_job(res, *id);
    const auto file = service_.weights_file(*id, kind);
    if (!file) return error(res, 404, "job '" + *id + "' has no finished iteration yet");
    std::ifstream in(*file, std::ios::binary);
    res.set_content(std::string(std::istreambuf_iterator<char>(in), {}), "application/json");
  });
  s.Post("/jobs/([^/]+)/cancel", [this](const httplib::Request& req, httplib::Response& res,
                                        const httplib::ContentReader& read) {
    if (!read_body(req, read, res)) return;  // unused, but read within the limit like any other
    const auto id = job_id(req, res);
    if (!id) return;
    if (!service_.cancel(*id)) return no_job(res, *id);
    const auto job = service_.get(*id);
    if (!job) return no_job(res, *id);  // deleted meanwhile
    reply(res, 200, to_json(*job));
  });
  s.Delete("/jobs/([^/]+)", [this](const httplib::Request& req, httplib::Response& res) {
    const auto id = job_id(req, res);
    if (!id) return;
    if (!service_.remove(*id)) return no_job(res, *id);
    reply(res, 200, {{"deleted", *id}});
  });
  s.Post(".*", [](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& read) {
    if (read_body(req, read, res)) error(res, 404, "no such route");
  });
}

}  // namespace locomod
