#include "server/jobs/request_origin_check.h"

#include <arpa/inet.h>

#include <algorithm>

namespace locomod {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

/// The name in "name[:port]" or "[v6]:port", lower case, without brackets.
std::string name_of(const std::string& authority) {
  if (!authority.empty() && authority.front() == '[') {
    const size_t close = authority.find(']');
    return lower(authority.substr(1, close == std::string::npos ? std::string::npos : close - 1));
  }
  const size_t colon = authority.find(':');
  // More than one colon: an IPv6 address without brackets, not a name and a port.
  if (colon != std::string::npos && authority.find(':', colon + 1) == std::string::npos)
    return lower(authority.substr(0, colon));
  return lower(authority);
}

/// "name:port" with the port `fallback` when none is given, so that "localhost" and
/// "localhost:80" compare equal.
std::string with_port(const std::string& authority, const std::string& fallback) {
  const size_t bracket = authority.rfind(']');
  const size_t colon = authority.rfind(':');
  const bool has_port = colon != std::string::npos && (bracket == std::string::npos ? authority.find(':') == colon
                                                                                     : colon > bracket);
  return lower(has_port ? authority : authority + ":" + fallback);
}

bool is_json(const std::string& content_type) {
  std::string media = lower(content_type.substr(0, content_type.find(';')));
  media.erase(media.find_last_not_of(" \t") + 1);
  media.erase(0, media.find_first_not_of(" \t"));
  return media == "application/json";
}

/// Whether `origin` ("http://host:port") names the server at `host` (the Host header).
bool same_origin(const std::string& origin, const std::string& host) {
  for (const auto& [scheme, port] : {std::pair<std::string, std::string>{"http://", "80"}, {"https://", "443"}})
    if (lower(origin.substr(0, scheme.size())) == scheme)
      return with_port(origin.substr(scheme.size()), port) == with_port(host, port);
  return false;  // "null" (a sandboxed or file page) or something else: never this server
}

}  // namespace

bool is_loopback(const std::string& host) {
  if (lower(host) == "localhost") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, host.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  in6_addr v6{};
  return inet_pton(AF_INET6, host.c_str(), &v6) == 1 && IN6_IS_ADDR_LOOPBACK(&v6);
}

RequestOriginCheck::RequestOriginCheck(std::vector<std::string> names) {
  for (const std::string& n : names) allow(n);
}

void RequestOriginCheck::allow(const std::string& name) { names_.push_back(name_of(name)); }

bool RequestOriginCheck::allowed_host(const std::string& host) const {
  const std::string name = name_of(host);
  return is_loopback(name) || std::find(names_.begin(), names_.end(), name) != names_.end();
}

std::optional<Refusal> RequestOriginCheck::check_host(const httplib::Request& req) const {
  if (req.get_header_value_count("Host") != 1) return Refusal{400, "a request needs one Host header"};
  if (!allowed_host(req.get_header_value("Host")))
    return Refusal{421, "this server does not answer to that Host: use 127.0.0.1, localhost or a name given to "
                        "`locomod serve --allowed-host`"};
  return std::nullopt;
}

std::optional<Refusal> RequestOriginCheck::check_change(const httplib::Request& req) const {
  const bool changes = req.method == "POST" || req.method == "PUT" || req.method == "PATCH" || req.method == "DELETE";
  if (!changes) return std::nullopt;
  if (!is_json(req.get_header_value("Content-Type")))
    return Refusal{415, req.method + " needs Content-Type: application/json"};
  if (req.has_header("Origin") && !same_origin(req.get_header_value("Origin"), req.get_header_value("Host")))
    return Refusal{403, "the request's Origin is not this server: cross-site requests are refused"};
  return std::nullopt;
}

}  // namespace locomod
