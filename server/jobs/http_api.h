// The job server's HTTP/JSON API over a JobService (cpp-httplib).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/jobs/connection_front.h"
#include "server/jobs/job_service.h"
#include "server/jobs/request_origin_check.h"

namespace locomod {

class CampaignService;
class EvalService;
class EventHub;

/// What the routes serve. Only the job service is required; routes of a part not given are not
/// there (404), or answer what they can without it.
struct ApiServices {
  JobService& jobs;
  EvalService* evals = nullptr;
  CampaignService* campaigns = nullptr;
  /// GET /events streams its events (feed it with job_events_for()); without one, no such route.
  EventHub* events = nullptr;
  /// GET /workers answers {"executor": "redis", "workers": what this returns}; without it, the
  /// local pool's thread count.
  std::function<nlohmann::json()> worker_heartbeats = {};
};

/// How the API meets its clients: connection limits and the Host names it answers to besides
/// loopback (the address it is bound to is added by bind()).
struct HttpOptions {
  ConnectionLimits connections;
  std::vector<std::string> allowed_hosts;
};

/// The job server's API and its dashboard: the routes of http_routes.h behind one gate, served
/// by a ConnectionFront. Every request must name an allowed Host (request_origin_check.h); with
/// a token every request but GET / must carry "Authorization: Bearer <token>" (else 401). Errors
/// are JSON {"error": message[, "problems": [...]]}.
class HttpApi {
 public:
  HttpApi(ApiServices services, std::string token, HttpOptions options = {});
  HttpApi(JobService& service, std::string token, HttpOptions options = {})
      : HttpApi(ApiServices{service}, std::move(token), std::move(options)) {}
  ~HttpApi();
  HttpApi(const HttpApi&) = delete;
  HttpApi& operator=(const HttpApi&) = delete;

  /// Binds host:port (port 0 picks a free one) and returns the port. Refuses (runtime_error) a
  /// non-loopback host without a token, and reports a port that cannot be bound.
  int bind(const std::string& host, int port);
  /// Serves requests until stop(); call after bind().
  void serve();
  /// Thread-safe, also before serve().
  void stop();
  /// The connection limit in force (ConnectionFront::max_connections()).
  size_t max_connections() const { return front_->max_connections(); }

 private:
  class Server;  // httplib's, running one request at a time from the front's connections
  void routes();
  ApiServices services_;
  std::string token_;
  RequestOriginCheck origins_;
  std::unique_ptr<Server> server_;
  std::unique_ptr<ConnectionFront> front_;
};

}  // namespace locomod
