#include "server/jobs/work_routes.h"

#include "server/execution/training_job.h"
#include "server/jobs/http_support.h"
#include "server/jobs/storage_full.h"

namespace locomod::http {

namespace {

void add_reads(httplib::Server& s, const std::string& base, IdKind kind, const WorkService& service) {
  s.Get(base, [service, key = base.substr(1)](const httplib::Request& req, httplib::Response& res) {
    ListQuery query;
    try {
      query = parse_list_query(req.params, service.schema);
    } catch (const BadListParameter& e) {
      return error(res, 400, e.what());
    }
    const ListPage<nlohmann::json> page = service.list(query);
    reply(res, 200, {{key, page.rows}, {"total", page.total}});
  });
  s.Get(base + "/([^/]+)", [service, kind](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, kind);
    if (!id) return;
    const auto answer = service.shown(*id);
    if (!answer) return no_such(res, kind, *id);
    reply(res, 200, *answer);
  });
}

void add_changes(httplib::Server& s, const std::string& base, IdKind kind, const WorkService& service) {
  s.Post(base + "/([^/]+)/cancel", [service, kind](const httplib::Request& req, httplib::Response& res,
                                                    const httplib::ContentReader& read) {
    if (!read_body(req, read, res)) return;  // unused, but read within the limit like any other
    const auto id = path_id(req, res, kind);
    if (!id) return;
    if (!service.cancel(*id)) return no_such(res, kind, *id);
    const auto answer = service.shown(*id);
    if (!answer) return no_such(res, kind, *id);  // deleted meanwhile
    reply(res, 200, *answer);
  });
  s.Delete(base + "/([^/]+)", [service, kind](const httplib::Request& req, httplib::Response& res) {
    const auto id = path_id(req, res, kind);
    if (!id) return;
    if (!service.remove(*id)) return no_such(res, kind, *id);
    reply(res, 200, {{"deleted", *id}});
  });
}

}  // namespace

void add_work_routes(httplib::Server& s, const std::string& base, IdKind kind, WorkService service) {
  add_reads(s, base, kind, service);
  add_changes(s, base, kind, service);
}

void add_submit_route(httplib::Server& s, const std::string& base, const std::string& what,
                      std::function<std::string(const nlohmann::json&)> submit) {
  // Every POST route takes a ContentReader: httplib calls those before it reads a body itself.
  s.Post(base, [submit, what](const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& read) {
    const std::optional<nlohmann::json> body = read_json_body(req, read, res);
    if (!body) return;
    try {
      reply(res, 201, {{"id", submit(*body)}});
    } catch (const JobError& e) {
      reply(res, 400, {{"error", "invalid " + what}, {"problems", e.problems()}});
    } catch (const StorageFull&) {
      error(res, 507, kStorageFullAnswer);
    }
  });
}

}  // namespace locomod::http
