// Who may talk to the job server from a browser: the Host a request names and, for a request
// that changes something, its Content-Type and Origin. Against DNS rebinding (a page whose
// name is made to point at 127.0.0.1 reads the API under its own name) and cross-site
// submissions (any page may POST a form or text/plain to localhost).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <httplib.h>

namespace locomod {

/// 127.0.0.0/8, ::1 or "localhost" (written as an address, not a name that starts like one).
bool is_loopback(const std::string& host);

/// Why a request is refused: the status and the message of its answer.
struct Refusal {
  int status;
  std::string message;
};

/// Accepts requests whose Host is loopback or one of `names` (any port); POST, PUT, PATCH and
/// DELETE also need Content-Type application/json and, when they carry an Origin, one naming
/// the same host and port as their Host.
class RequestOriginCheck {
 public:
  explicit RequestOriginCheck(std::vector<std::string> names = {});
  /// Adds a name (a host name or an address; any port) requests may give as their Host.
  void allow(const std::string& name);
  /// A refusal when the request has no Host, or one not allowed (421).
  std::optional<Refusal> check_host(const httplib::Request& req) const;
  /// For a request that changes something, a refusal without application/json (415) or with
  /// an Origin of another site (403).
  std::optional<Refusal> check_change(const httplib::Request& req) const;

 private:
  bool allowed_host(const std::string& host) const;
  std::vector<std::string> names_;  // lower case
};

}  // namespace locomod
