#include "server/jobs/http_support.h"

#include "core/json_intake.h"
#include "server/jobs/work_ids.h"

namespace locomod::http {

namespace {

// Past kMaxBody a body is still read and thrown away, so that the connection stays in step for
// its next request, but only this far: a client sending more is not worth the time.
constexpr size_t kMaxDrain = 64 << 20;

}  // namespace

void reply(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  // Strings in an answer may hold bytes nobody checked (a worker's error message); replacing
  // invalid UTF-8 rather than throwing keeps every answer valid JSON.
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n", "application/json");
}

void error(httplib::Response& res, int status, const std::string& message) {
  reply(res, status, {{"error", message}});
}

void too_large(httplib::Response& res) {
  error(res, 413, "request body larger than " + std::to_string(kMaxBody) + " bytes");
}

std::optional<std::string> read_body(const httplib::Request& req, const httplib::ContentReader& read,
                                     httplib::Response& res) {
  // A request without either framing has no body (RFC 9112, 6.3); httplib would wait for the
  // client to close instead.
  if (!req.has_header("Content-Length") && !req.has_header("Transfer-Encoding")) return std::string();
  std::string body;
  size_t seen = 0;
  const auto keep = [&](const char* data, size_t n) {
    seen += n;
    if (seen <= kMaxBody) body.append(data, n);
    return seen <= kMaxDrain;
  };
  const bool complete = read(keep);
  if (seen > kMaxBody || res.status == 413) {  // 413: httplib refused the Content-Length
    too_large(res);
    return std::nullopt;
  }
  if (!complete) {
    error(res, 400, "request body could not be read");
    return std::nullopt;
  }
  return body;
}

std::optional<nlohmann::json> read_json_body(const httplib::Request& req, const httplib::ContentReader& read,
                                             httplib::Response& res) {
  const std::optional<std::string> text = read_body(req, read, res);
  if (!text) return std::nullopt;
  try {
    return parse_json_text(*text, "request body", {kMaxBody, JsonLimits{}.max_depth});
  } catch (const std::runtime_error& e) {
    error(res, 400, e.what());
    return std::nullopt;
  }
}

std::optional<std::string> path_id(const httplib::Request& req, httplib::Response& res, IdKind kind, int index) {
  const std::string id = req.matches[index];
  if (is_id(kind, id)) return id;
  const std::string what = id_kind_name(kind);
  error(res, 404, "no such " + what + ": " + what + " ids are '" + id_prefix(kind) + "' and 16 hex digits");
  return std::nullopt;
}

void no_such(httplib::Response& res, IdKind kind, const std::string& id) {
  error(res, 404, std::string("no ") + id_kind_name(kind) + " '" + id + "'");
}

nlohmann::json optional(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(); }

}  // namespace locomod::http
