#include <fstream>
#include <iterator>

#include "core/plugin_json.h"
#include "server/jobs/http_routes.h"
#include "server/jobs/http_support.h"
#include "server/jobs/work_routes.h"

namespace locomod {

nlohmann::json to_json(const JobSummary& j) {
  nlohmann::json time_left;
  if (is_final(j.status)) time_left = 0.0;
  else if (j.seconds_per_iteration > 0) time_left = j.seconds_per_iteration * (j.iterations - j.iteration);
  return {{"id", j.id},
          {"name", j.name},
          {"behaviour", j.behaviour},
          {"robot", j.robot},
          {"state", to_string(j.status)},
          {"error", j.error},
          {"iteration", j.iteration},
          {"iterations", j.iterations},
          {"sigma", http::optional(j.sigma)},
          {"mean_reward", http::optional(j.mean_reward)},
          {"best_mean_reward", http::optional(j.best_mean_reward)},
          {"best_max_reward", http::optional(j.best_max_reward)},
          {"seconds_per_iteration", j.seconds_per_iteration},
          {"time_left_s", time_left},
          {"created", j.created},
          {"updated", j.updated}};
}

namespace http {

namespace {

/// What the server is: its health and version, and the behaviours it knows.
void add_server_routes(httplib::Server& s, JobService& jobs) {
  s.Get("/health", [&jobs](const httplib::Request&, httplib::Response& res) {
    reply(res, 200, {{"status", "ok"}, {"version", LOCOMOD_VERSION}, {"workers", jobs.executor().workers()}});
  });
  s.Get("/plugins", [&jobs](const httplib::Request&, httplib::Response& res) {
    reply(res, 200, describe_registry(jobs.plugins()));
  });
}

/// A job's curve and definition.
void add_job_details(httplib::Server& s, JobService& jobs) {
  s.Get("/jobs/([^/]+)/curve", [&jobs](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, IdKind::job);
    if (!id) return;
    if (!jobs.get(*id)) return no_such(res, IdKind::job, *id);
    reply(res, 200, {{"id", *id}, {"curve", jobs.curve(*id)}});
  });
  s.Get("/jobs/([^/]+)/job", [&jobs](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, IdKind::job);
    if (!id) return;
    auto definition = jobs.definition(*id);
    if (!definition) return no_such(res, IdKind::job, *id);
    (*definition)["id"] = *id;
    reply(res, 200, *definition);
  });
}

/// A job's weight files.
void add_job_weights(httplib::Server& s, JobService& jobs) {
  s.Get("/jobs/([^/]+)/weights/([^/]+)", [&jobs](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, IdKind::job);
    if (!id) return;
    const std::string kind = req.matches[2];
    if (kind != "latest" && kind != "best_mean" && kind != "best_max")
      return error(res, 404, "no such weight set (known: latest, best_mean, best_max)");
    if (!jobs.get(*id)) return no_such(res, IdKind::job, *id);
    const auto file = jobs.weights_file(*id, kind);
    if (!file) return error(res, 404, "job '" + *id + "' has no finished iteration yet");
    std::ifstream in(*file, std::ios::binary);
    res.set_content(std::string(std::istreambuf_iterator<char>(in), {}), "application/json");
  });
}

}  // namespace

void add_job_routes(httplib::Server& s, JobService& jobs) {
  add_server_routes(s, jobs);
  add_submit_route(s, "/jobs", "job", [&jobs](const nlohmann::json& body) { return jobs.submit(body); });
  add_work_routes(s, "/jobs", IdKind::job, summaries_of(jobs));
  add_job_details(s, jobs);
  add_job_weights(s, jobs);
}

}  // namespace http
}  // namespace locomod
