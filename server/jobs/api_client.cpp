#include "server/jobs/api_client.h"

#include <httplib.h>

#include "core/json_intake.h"

namespace locomod {

namespace {

nlohmann::json answer(const httplib::Result& res, const std::string& url, const std::string& what) {
  if (!res) throw ApiError(0, url + ": " + what + ": " + httplib::to_string(res.error()));
  nlohmann::json body;
  try {
    body = parse_json_text(res->body, "answer");
  } catch (const std::runtime_error&) {
    if (res->status >= 200 && res->status < 300) throw ApiError(res->status, url + ": " + what + ": answer is not JSON");
  }
  if (res->status >= 200 && res->status < 300) return body;
  std::string msg = url + ": " + what + ": HTTP " + std::to_string(res->status);
  if (body.is_object() && body.contains("error")) msg += ": " + body["error"].get<std::string>();
  if (body.is_object() && body.contains("problems"))
    for (const auto& p : body["problems"]) msg += "\n  " + p.get<std::string>();
  throw ApiError(res->status, msg);
}

}  // namespace

ApiClient::ApiClient(const std::string& server_url, std::string token, double timeout_s)
    : url_(server_url), token_(std::move(token)), client_(std::make_unique<httplib::Client>(server_url)) {
  const bool http = server_url.rfind("http://", 0) == 0 || server_url.rfind("https://", 0) == 0;
  if (!http || !client_->is_valid()) throw ApiError(0, server_url + ": not a server URL (expected http://host:port)");
  const auto t = std::chrono::duration<double>(timeout_s);
  client_->set_connection_timeout(std::chrono::duration_cast<std::chrono::microseconds>(t));
  client_->set_read_timeout(std::chrono::duration_cast<std::chrono::microseconds>(t));
  if (!token_.empty()) client_->set_bearer_token_auth(token_.c_str());
}

ApiClient::~ApiClient() = default;

nlohmann::json ApiClient::get(const std::string& path) { return answer(client_->Get(path.c_str()), url_, "GET " + path); }

nlohmann::json ApiClient::post(const std::string& path, const std::string& body) {
  return answer(client_->Post(path.c_str(), body, "application/json"), url_, "POST " + path);
}

nlohmann::json ApiClient::del(const std::string& path) {
  // The server takes only application/json for a request that changes something, body or not.
  return answer(client_->Delete(path.c_str(), "", "application/json"), url_, "DELETE " + path);
}

}  // namespace locomod
