// Before httplib: the evaluation headers bring Eigen, whose parameter names glibc's <resolv.h>
// (included by httplib) turns into macros.
#include "server/jobs/eval_service.h"

#include <fstream>
#include <iterator>

#include "core/json_intake.h"
#include "server/jobs/http_routes.h"
#include "server/jobs/http_support.h"
#include "server/jobs/storage_full.h"

namespace locomod::http {

namespace {

constexpr size_t kMaxPlanPath = 200;

void no_eval(httplib::Response& res, const std::string& id) { error(res, 404, "no evaluation '" + id + "'"); }

void refused(httplib::Response& res, const PlanError& e) {
  reply(res, 400, {{"error", "invalid evaluation plan"}, {"problems", e.problems()}});
}

const char* content_type(const std::string& name) {
  const std::string ext = name.substr(name.rfind('.') + 1);
  return ext == "html" ? "text/html; charset=utf-8" : ext == "csv" ? "text/csv; charset=utf-8" : "application/json";
}

}  // namespace

void add_eval_routes(httplib::Server& s, EvalService& evals) {
  s.Post("/evals", [&evals](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& read) {
    const std::optional<nlohmann::json> body = read_json_body(req, read, res);
    if (!body) return;
    // The plan's file name on the client (`locomod submit` sends it), so that report.json names
    // the plan as `locomod eval` of that file does. Only a label: nothing is read from it.
    const std::string path = req.has_param("path") ? req.get_param_value("path") : "submitted plan";
    if (path.empty() || path.size() > kMaxPlanPath || printable(path, kMaxPlanPath) != path)
      return reply(res, 400, {{"error", "invalid request"},
                              {"problems", {"query 'path': expected 1 to 200 printable ASCII characters"}}});
    try {
      reply(res, 201, {{"id", evals.submit(*body, path)}});
    } catch (const PlanError& e) {
      refused(res, e);
    } catch (const StorageFull&) {
      error(res, 507, kStorageFullAnswer);
    }
  });
  s.Get("/evals", [&evals](const httplib::Request&, httplib::Response& res) {
    nlohmann::json list = nlohmann::json::array();
    for (const EvalSummary& e : evals.list()) list.push_back(to_json(e));
    reply(res, 200, {{"evals", list}});
  });
  s.Get("/evals/([^/]+)", [&evals](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, "evaluation");
    if (!id) return;
    const auto e = evals.get(*id);
    if (!e) return no_eval(res, *id);
    reply(res, 200, to_json(*e));
  });
  s.Get("/evals/([^/]+)/(report\\.html|report\\.json|report\\.csv|recordings/[^/]+)",
        [&evals](const httplib::Request& req, httplib::Response& res) {
          const auto id = path_id(req, res, "evaluation");
          if (!id) return;
          if (!evals.get(*id)) return no_eval(res, *id);
          const std::string name = req.matches[2];
          const auto file = evals.report_file(*id, name);
          if (!file) return error(res, 404, "evaluation '" + *id + "' has no such report file (yet)");
          std::ifstream in(*file, std::ios::binary);
          res.set_content(std::string(std::istreambuf_iterator<char>(in), {}), content_type(name));
        });
  s.Post("/evals/([^/]+)/cancel", [&evals](const httplib::Request& req, httplib::Response& res,
                                          const httplib::ContentReader& read) {
    if (!read_body(req, read, res)) return;  // unused, but read within the limit like any other
    const auto id = path_id(req, res, "evaluation");
    if (!id) return;
    if (!evals.cancel(*id)) return no_eval(res, *id);
    const auto e = evals.get(*id);
    if (!e) return no_eval(res, *id);  // deleted meanwhile
    reply(res, 200, to_json(*e));
  });
  s.Delete("/evals/([^/]+)", [&evals](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, "evaluation");
    if (!id) return;
    if (!evals.remove(*id)) return no_eval(res, *id);
    reply(res, 200, {{"deleted", *id}});
  });
  s.Post("/jobs/([^/]+)/evaluate", [&evals](const httplib::Request& req, httplib::Response& res,
                                           const httplib::ContentReader& read) {
    const std::optional<nlohmann::json> body = read_json_body(req, read, res);
    if (!body) return;
    const auto id = path_id(req, res, "job");
    if (!id) return;
    if (!body->is_object() || !body->contains("plan") || body->size() != 1)
      return reply(res, 400, {{"error", "invalid request"},
                              {"problems", {"top level: expected {\"plan\": <plan or path under docs/plans/>}"}}});
    try {
      const auto eval = evals.evaluate_job(*id, body->at("plan"));
      if (!eval) return error(res, 404, "no job '" + *id + "'");
      reply(res, 201, {{"id", *eval}});
    } catch (const PlanError& e) {
      refused(res, e);
    } catch (const StorageFull&) {
      error(res, 507, kStorageFullAnswer);
    }
  });
}

}  // namespace locomod::http
