#include <fstream>
#include <iterator>

#include "core/plugin_json.h"
#include "server/jobs/http_routes.h"
#include "server/jobs/http_support.h"
#include "server/jobs/storage_full.h"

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

void no_job(httplib::Response& res, const std::string& id) { error(res, 404, "no job '" + id + "'"); }

}  // namespace

void add_job_routes(httplib::Server& s, JobService& jobs) {
  s.Get("/health", [&jobs](const httplib::Request&, httplib::Response& res) {
    reply(res, 200, {{"status", "ok"}, {"version", LOCOMOD_VERSION}, {"workers", jobs.executor().workers()}});
  });
  s.Get("/plugins", [&jobs](const httplib::Request&, httplib::Response& res) {
    reply(res, 200, describe_registry(jobs.plugins()));
  });
  // Every POST route takes a ContentReader: httplib calls those before it reads a body itself.
  s.Post("/jobs", [&jobs](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& read) {
    const std::optional<nlohmann::json> body = read_json_body(req, read, res);
    if (!body) return;
    try {
      reply(res, 201, {{"id", jobs.submit(*body)}});
    } catch (const JobError& e) {
      reply(res, 400, {{"error", "invalid job"}, {"problems", e.problems()}});
    } catch (const StorageFull&) {
      error(res, 507, kStorageFullAnswer);
    }
  });
  s.Get("/jobs", [&jobs](const httplib::Request&, httplib::Response& res) {
    nlohmann::json list = nlohmann::json::array();
    for (const JobSummary& j : jobs.list()) list.push_back(to_json(j));
    reply(res, 200, {{"jobs", list}});
  });
  s.Get("/jobs/([^/]+)", [&jobs](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, "job");
    if (!id) return;
    const auto job = jobs.get(*id);
    if (!job) return no_job(res, *id);
    reply(res, 200, to_json(*job));
  });
  s.Get("/jobs/([^/]+)/curve", [&jobs](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, "job");
    if (!id) return;
    if (!jobs.get(*id)) return no_job(res, *id);
    reply(res, 200, {{"id", *id}, {"curve", jobs.curve(*id)}});
  });
  s.Get("/jobs/([^/]+)/job", [&jobs](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, "job");
    if (!id) return;
    auto definition = jobs.definition(*id);
    if (!definition) return no_job(res, *id);
    (*definition)["id"] = *id;
    reply(res, 200, *definition);
  });
  s.Get("/jobs/([^/]+)/weights/([^/]+)", [&jobs](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, "job");
    if (!id) return;
    const std::string kind = req.matches[2];
    if (kind != "latest" && kind != "best_mean" && kind != "best_max")
      return error(res, 404, "no such weight set (known: latest, best_mean, best_max)");
    if (!jobs.get(*id)) return no_job(res, *id);
    const auto file = jobs.weights_file(*id, kind);
    if (!file) return error(res, 404, "job '" + *id + "' has no finished iteration yet");
    std::ifstream in(*file, std::ios::binary);
    res.set_content(std::string(std::istreambuf_iterator<char>(in), {}), "application/json");
  });
  s.Post("/jobs/([^/]+)/cancel", [&jobs](const httplib::Request& req, httplib::Response& res,
                                        const httplib::ContentReader& read) {
    if (!read_body(req, read, res)) return;  // unused, but read within the limit like any other
    const auto id = path_id(req, res, "job");
    if (!id) return;
    if (!jobs.cancel(*id)) return no_job(res, *id);
    const auto job = jobs.get(*id);
    if (!job) return no_job(res, *id);  // deleted meanwhile
    reply(res, 200, to_json(*job));
  });
  s.Delete("/jobs/([^/]+)", [&jobs](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, "job");
    if (!id) return;
    if (!jobs.remove(*id)) return no_job(res, *id);
    reply(res, 200, {{"deleted", *id}});
  });
}

}  // namespace http
}  // namespace locomod
