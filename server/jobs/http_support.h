// What every route of the HTTP API shares: JSON answers and errors, bodies read within a limit,
// ids taken from the path. Route files (http_routes.h) use these; only http_api.cpp sets up the
// server itself.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "server/jobs/work_ids.h"

namespace locomod::http {

/// A request body: a job file with inline paths is a few kB, a campaign of inlined job files or
/// an evaluation plan a few tens.
constexpr size_t kMaxBody = 1 << 20;

/// Answers `body` as JSON; invalid UTF-8 in strings is replaced, never thrown.
void reply(httplib::Response& res, int status, const nlohmann::json& body);
/// Answers {"error": message}.
void error(httplib::Response& res, int status, const std::string& message);
void too_large(httplib::Response& res);

/// The body, at most kMaxBody bytes as delivered (after any decompression), or nothing after a
/// 413 or 400 was answered. (A multipart upload is refused before: it is not application/json.) httplib holds only a
/// Content-Length to its payload limit: it would read a chunked, unsized or compressed body whole.
std::optional<std::string> read_body(const httplib::Request& req, const httplib::ContentReader& read,
                                     httplib::Response& res);
/// The body parsed as JSON within the limits of core/json_intake, or nothing after a 400/413.
std::optional<nlohmann::json> read_json_body(const httplib::Request& req, const httplib::ContentReader& read,
                                             httplib::Response& res);

/// Path segment `index` when it has the form of the ids of `kind` (is_id), or nothing after a
/// 404 that names the kind. A segment that no id can be is not echoed: it holds whatever bytes
/// the client chose.
std::optional<std::string> path_id(const httplib::Request& req, httplib::Response& res, IdKind kind, int index = 1);

/// Answers 404 "no job 'ID'" (evaluation, campaign): an id of the kind's form that names nothing.
void no_such(httplib::Response& res, IdKind kind, const std::string& id);

/// null for nothing, else the number.
nlohmann::json optional(const std::optional<double>& x);

}  // namespace locomod::http
