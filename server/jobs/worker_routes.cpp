#include "server/jobs/http_routes.h"
#include "server/jobs/http_support.h"

namespace locomod::http {

void add_worker_routes(httplib::Server& s, JobService& jobs, std::function<nlohmann::json()> heartbeats) {
  s.Get("/workers", [&jobs, heartbeats](const httplib::Request&, httplib::Response& res) {
    if (!heartbeats) {
      reply(res, 200, {{"executor", "local"}, {"threads", jobs.executor().workers()}, {"workers", nlohmann::json::array()}});
      return;
    }
    try {
      reply(res, 200, {{"executor", "redis"}, {"workers", heartbeats()}});
    } catch (const std::exception& e) {
      error(res, 503, std::string("cannot read the workers' heartbeats: ") + e.what());
    }
  });
}

}  // namespace locomod::http
