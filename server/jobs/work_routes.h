// The routes that every kind of the server's work (jobs, evaluations, campaigns) answers alike.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "server/jobs/list_query.h"
#include "server/jobs/work_ids.h"

namespace locomod::http {

/// What the shared routes ask of one kind's service.
struct WorkService {
  ListSchema schema;  // what GET {base} takes in its query string
  std::function<ListPage<nlohmann::json>(const ListQuery&)> list;  // what GET {base} answers
  /// What GET {base}/{id} answers; nothing for no such work.
  std::function<std::optional<nlohmann::json>(const std::string& id)> shown;
  std::function<bool(const std::string& id)> cancel, remove;  // false for no such work
};

/// The WorkService of a service whose list(ListQuery) and get(id) give summaries that have a
/// to_json.
template <class Service>
WorkService summaries_of(Service& service, ListSchema schema) {
  return {std::move(schema),
          [&service](const ListQuery& q) {
            ListPage<nlohmann::json> out;
            const auto page = service.list(q);
            for (const auto& summary : page.rows) out.rows.push_back(to_json(summary));
            out.total = page.total;
            return out;
          },
          [&service](const std::string& id) -> std::optional<nlohmann::json> {
            const auto summary = service.get(id);
            if (!summary) return std::nullopt;
            return to_json(*summary);
          },
          [&service](const std::string& id) { return service.cancel(id); },
          [&service](const std::string& id) { return service.remove(id); }};
}

/// GET {base} ({"<base without '/'>": a page of the list, "total": rows matched}; 400 naming a
/// bad query parameter, see parse_list_query), GET {base}/{id}, POST {base}/{id}/cancel (answers
/// what GET answers after the cancel) and DELETE {base}/{id} ({"deleted": id}); ids of `kind`.
void add_work_routes(httplib::Server& s, const std::string& base, IdKind kind, WorkService service);

/// POST {base}: 201 {"id"} of what `submit` made of the body; 400 {"error": "invalid <what>",
/// "problems"} when it throws JobError; 507 when there is no room to store it.
void add_submit_route(httplib::Server& s, const std::string& base, const std::string& what,
                      std::function<std::string(const nlohmann::json&)> submit);

}  // namespace locomod::http
