#include <fstream>
#include <iterator>

#include "core/plugin_json.h"
#include "server/jobs/http_routes.h"
#include "server/jobs/http_support.h"
#include "server/jobs/storage_full.h"
#include "server/jobs/weight_files.h"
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
          {"updated", j.updated},
          {"notes", j.notes},
          {"tags", j.tags},
          {"campaign", j.campaign},
          {"step", j.step}};
}

nlohmann::json to_json(const JobLogLine& line) {
  return {{"time", line.time}, {"level", line.level}, {"text", line.text}};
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

/// A job's curve, log and definition.
void add_job_details(httplib::Server& s, JobService& jobs) {
  s.Get("/jobs/([^/]+)/curve", [&jobs](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, IdKind::job);
    if (!id) return;
    if (!jobs.get(*id)) return no_such(res, IdKind::job, *id);
    reply(res, 200, {{"id", *id}, {"curve", jobs.curve(*id)}});
  });
  s.Get("/jobs/([^/]+)/log", [&jobs](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, IdKind::job);
    if (!id) return;
    if (!jobs.get(*id)) return no_such(res, IdKind::job, *id);
    nlohmann::json lines = nlohmann::json::array();
    for (const JobLogLine& line : jobs.log(*id)) lines.push_back(to_json(line));
    reply(res, 200, {{"id", *id}, {"lines", lines}});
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
    if (!WeightFiles::is_kind(kind))
      return error(res, 404, std::string("no such weight set (known: ") + WeightFiles::kinds() + ")");
    if (!jobs.get(*id)) return no_such(res, IdKind::job, *id);
    const auto file = jobs.weights_file(*id, kind);
    if (!file && kind == "best_holdout")
      return error(res, 404, "job '" + *id + "' has no best_holdout weights (it has no held-out seeds, or none was scored yet)");
    if (!file) return error(res, 404, "job '" + *id + "' has no finished iteration yet");
    std::ifstream in(*file, std::ios::binary);
    res.set_content(std::string(std::istreambuf_iterator<char>(in), {}), "application/json");
  });
}

/// POST /jobs/check: what POST /jobs would say of the file, every field in one pass, storing
/// nothing: {"ok", "problems", "unchecked" (fields that wait for the others to be right)}.
void add_job_check(httplib::Server& s, JobService& jobs) {
  s.Post("/jobs/check", [&jobs](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& read) {
    const std::optional<nlohmann::json> body = read_json_body(req, read, res);
    if (!body) return;
    const JobCheck checked = jobs.check(*body);
    reply(res, 200, {{"ok", checked.problems.empty()}, {"problems", checked.problems}, {"unchecked", checked.unchecked}});
  });
}

/// The user's notes and tags of a job, as PATCH /jobs/{id} takes them.
constexpr size_t kMaxNotes = 10000, kMaxTags = 32, kMaxTag = 64;

/// Every problem of a PATCH body, each naming its field; empty when it can be stored.
std::vector<std::string> note_problems(const nlohmann::json& body) {
  std::vector<std::string> out;
  if (!body.is_object()) return {"the body is not a JSON object"};
  for (const auto& [key, value] : body.items())
    if (key != "notes" && key != "tags") out.push_back("field '" + key + "': unknown (known: notes, tags)");
  if (body.contains("notes") && (!body["notes"].is_string() || body["notes"].get<std::string>().size() > kMaxNotes))
    out.push_back("field 'notes': a string of at most " + std::to_string(kMaxNotes) + " bytes");
  if (body.contains("tags")) {
    const nlohmann::json& tags = body["tags"];
    if (!tags.is_array() || tags.size() > kMaxTags) out.push_back("field 'tags': a list of at most " +
                                                                  std::to_string(kMaxTags) + " tags");
    else
      for (size_t i = 0; i < tags.size(); ++i)
        if (!tags[i].is_string() || tags[i].get<std::string>().empty() || tags[i].get<std::string>().size() > kMaxTag ||
            tags[i].get<std::string>().find(',') != std::string::npos)
          out.push_back("field 'tags[" + std::to_string(i) + "]': a tag is 1 to " + std::to_string(kMaxTag) +
                        " bytes without a comma");
  }
  return out;
}

/// PATCH /jobs/{id} {"notes"?, "tags"?}: the user's notes on the job; answers its summary.
void add_job_notes(httplib::Server& s, JobService& jobs) {
  s.Patch("/jobs/([^/]+)", [&jobs](const httplib::Request& req, httplib::Response& res,
                                   const httplib::ContentReader& read) {
    const std::optional<nlohmann::json> body = read_json_body(req, read, res);
    if (!body) return;
    const auto id = path_id(req, res, IdKind::job);
    if (!id) return;
    if (const auto problems = note_problems(*body); !problems.empty())
      return reply(res, 400, {{"error", "invalid notes"}, {"problems", problems}});
    JobNotes change;
    if (body->contains("notes")) change.notes = (*body)["notes"].get<std::string>();
    if (body->contains("tags")) change.tags = (*body)["tags"].get<std::vector<std::string>>();
    try {
      if (!jobs.annotate(*id, change)) return no_such(res, IdKind::job, *id);
    } catch (const StorageFull&) {
      return error(res, 507, kStorageFullAnswer);
    }
    const auto job = jobs.get(*id);
    if (!job) return no_such(res, IdKind::job, *id);
    reply(res, 200, to_json(*job));
  });
}

}  // namespace

void add_job_routes(httplib::Server& s, JobService& jobs) {
  add_server_routes(s, jobs);
  add_submit_route(s, "/jobs", "job", [&jobs](const nlohmann::json& body) { return jobs.submit(body); });
  add_job_check(s, jobs);
  add_work_routes(s, "/jobs", IdKind::job, summaries_of(jobs, job_list_schema()));
  add_job_details(s, jobs);
  add_job_weights(s, jobs);
  add_job_notes(s, jobs);
}

}  // namespace http
}  // namespace locomod
