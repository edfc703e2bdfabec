// A client of the job server's HTTP API, for the `locomod submit|jobs|status|cancel|weights`
// commands and the tests.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace httplib {
class Client;
}

namespace locomod {

/// A refused or failed request: the HTTP status (0 when the server was unreachable) and the
/// server's message, with every listed problem on its own line.
class ApiError : public std::runtime_error {
 public:
  ApiError(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

/// One server at http://host:port, with an optional bearer token.
class ApiClient {
 public:
  ApiClient(const std::string& server_url, std::string token, double timeout_s = 30);
  ~ApiClient();
  ApiClient(const ApiClient&) = delete;
  ApiClient& operator=(const ApiClient&) = delete;

  /// Sends a request; returns the JSON body of a 2xx answer, else throws ApiError.
  nlohmann::json get(const std::string& path);
  nlohmann::json post(const std::string& path, const std::string& body = "{}");
  nlohmann::json del(const std::string& path);

 private:
  std::string url_, token_;
  std::unique_ptr<httplib::Client> client_;
};

}  // namespace locomod
