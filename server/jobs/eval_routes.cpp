// Before httplib: the evaluation headers bring Eigen, whose parameter names glibc's <resolv.h>
// (included by httplib) turns into macros.
#include "server/jobs/eval_service.h"

#include <fstream>
#include <iterator>

#include "core/json_intake.h"
#include "server/jobs/http_routes.h"
#include "server/jobs/http_support.h"
#include "server/jobs/storage_full.h"
#include "server/jobs/work_routes.h"

namespace locomod::http {

namespace {

constexpr size_t kMaxPlanPath = 200;


void refused(httplib::Response& res, const PlanError& e) {
  reply(res, 400, {{"error", "invalid evaluation plan"}, {"problems", e.problems()}});
}

const char* content_type(const std::string& name) {
  const std::string ext = name.substr(name.rfind('.') + 1);
  return ext == "html" ? "text/html; charset=utf-8" : ext == "csv" ? "text/csv; charset=utf-8" : "application/json";
}

/// Submitting a plan, alone or for a job's weights.
void add_eval_submissions(httplib::Server& s, EvalService& evals) {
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
  s.Post("/jobs/([^/]+)/evaluate", [&evals](const httplib::Request& req, httplib::Response& res,
                                           const httplib::ContentReader& read) {
    const std::optional<nlohmann::json> body = read_json_body(req, read, res);
    if (!body) return;
    const auto id = path_id(req, res, IdKind::job);
    if (!id) return;
    if (!body->is_object() || !body->contains("plan") || body->size() != 1)
      return reply(res, 400, {{"error", "invalid request"},
                              {"problems", {"top level: expected {\"plan\": <plan or path under plans/>}"}}});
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

/// An evaluation's report files.
void add_eval_reports(httplib::Server& s, EvalService& evals) {
  s.Get("/evals/([^/]+)/(report\\.html|report\\.json|report\\.csv|recordings/[^/]+)",
        [&evals](const httplib::Request& req, httplib::Response& res) {
          const auto id = path_id(req, res, IdKind::eval);
          if (!id) return;
          if (!evals.get(*id)) return no_such(res, IdKind::eval, *id);
          const std::string name = req.matches[2];
          const auto file = evals.report_file(*id, name);
          if (!file) return error(res, 404, "evaluation '" + *id + "' has no such report file (yet)");
          std::ifstream in(*file, std::ios::binary);
          res.set_content(std::string(std::istreambuf_iterator<char>(in), {}), content_type(name));
        });
}

}  // namespace

void add_eval_routes(httplib::Server& s, EvalService& evals) {
  add_eval_submissions(s, evals);
  add_work_routes(s, "/evals", IdKind::eval, summaries_of(evals, eval_list_schema()));
  add_eval_reports(s, evals);
}

}  // namespace locomod::http
