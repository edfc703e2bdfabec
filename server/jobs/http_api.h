// The job server's HTTP/JSON API over a JobService (cpp-httplib).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "server/jobs/job_service.h"

namespace locomod {

class CampaignService;
class EvalService;
class EventHub;

/// 127.0.0.0/8, ::1 or "localhost": the only addresses a server without a token may listen on.
bool is_loopback(const std::string& host);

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

/// The job server's API and its dashboard: the routes of http_routes.h behind one gate. With a
/// token every request but GET / must carry "Authorization: Bearer <token>" (else 401). Errors
/// are JSON {"error": message[, "problems": [...]]}.
class HttpApi {
 public:
  HttpApi(ApiServices services, std::string token);
  HttpApi(JobService& service, std::string token) : HttpApi(ApiServices{service}, std::move(token)) {}
  ~HttpApi();
  HttpApi(const HttpApi&) = delete;
  HttpApi& operator=(const HttpApi&) = delete;

  /// Binds host:port (port 0 picks a free one) and returns the port. Refuses (runtime_error) a
  /// non-loopback host without a token, and reports a port that cannot be bound.
  int bind(const std::string& host, int port);
  /// Serves requests until stop(); call after bind().
  void serve();
  void stop();

 private:
  class Server;  // httplib's, with room to queue a burst of connections
  void routes();
  ApiServices services_;
  std::string token_;
  std::unique_ptr<Server> server_;
};

}  // namespace locomod
