#include "server/cluster/redis_connection.h"

#include <hiredis/hiredis.h>

#include <cmath>
#include <stdexcept>

namespace locomod {

namespace {
timeval to_timeval(double s) {
  timeval tv;
  tv.tv_sec = static_cast<time_t>(s);
  tv.tv_usec = static_cast<suseconds_t>(std::fmod(s, 1.0) * 1e6);
  return tv;
}

int parse_int(const std::string& url, const std::string& text, const char* what, int lo, int hi) {
  size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || v < lo || v > hi)
    throw std::invalid_argument("redis URL '" + url + "': bad " + what + " '" + text + "'");
  return v;
}
}  // namespace

RedisAddress parse_redis_url(const std::string& url) {
  std::string rest = url;
  if (rest.rfind("redis://", 0) == 0) rest = rest.substr(8);
  else if (rest.find("://") != std::string::npos)
    throw std::invalid_argument("redis URL '" + url + "': only redis:// is supported");
  RedisAddress a;
  const size_t slash = rest.find('/');
  if (slash != std::string::npos) {
    if (slash + 1 < rest.size()) a.db = parse_int(url, rest.substr(slash + 1), "database", 0, 1 << 20);
    rest = rest.substr(0, slash);
  }
  const size_t colon = rest.rfind(':');
  if (colon != std::string::npos) {
    a.port = parse_int(url, rest.substr(colon + 1), "port", 1, 65535);
    rest = rest.substr(0, colon);
  }
  if (rest.find('@') != std::string::npos)
    throw std::invalid_argument("redis URL '" + url + "': passwords are not supported, use a trusted network");
  if (!rest.empty()) a.host = rest;
  return a;
}

void RedisReplyDeleter::operator()(redisReply* r) const { freeReplyObject(r); }

RedisConnection::RedisConnection(const std::string& url, double timeout_s) : url_(url) {
  const RedisAddress a = parse_redis_url(url);
  ctx_ = redisConnectWithTimeout(a.host.c_str(), a.port, to_timeval(timeout_s));
  if (!ctx_) throw RedisIoError("redis " + url + ": cannot allocate a connection");
  if (ctx_->err) fail("cannot connect");
  if (redisSetTimeout(ctx_, to_timeval(timeout_s)) != REDIS_OK) fail("cannot set the timeout");
  if (a.db != 0) command({"SELECT", std::to_string(a.db)});
}

RedisConnection::~RedisConnection() { redisFree(ctx_); }

void RedisConnection::fail(const std::string& what) const {
  throw RedisIoError("redis " + url_ + ": " + what + (ctx_ && ctx_->err ? std::string(": ") + ctx_->errstr : ""));
}

void RedisConnection::append(const std::vector<std::string>& args) {
  std::vector<const char*> argv;
  std::vector<size_t> lens;
  for (const std::string& a : args) {
    argv.push_back(a.data());
    lens.push_back(a.size());
  }
  if (redisAppendCommandArgv(ctx_, static_cast<int>(argv.size()), argv.data(), lens.data()) != REDIS_OK)
    fail("cannot send " + args.at(0));
}

RedisReply RedisConnection::read() {
  void* r = nullptr;
  if (redisGetReply(ctx_, &r) != REDIS_OK || !r) fail("connection lost");
  return RedisReply(static_cast<redisReply*>(r));
}

RedisReply RedisConnection::command(const std::vector<std::string>& args) {
  append(args);
  RedisReply r = read();
  if (is_error(r.get())) throw std::runtime_error("redis " + url_ + ": " + args.at(0) + ": " + reply_text(r.get()));
  return r;
}

std::vector<RedisReply> RedisConnection::pipeline(const std::vector<std::vector<std::string>>& commands) {
  for (const auto& c : commands) append(c);
  std::vector<RedisReply> out;
  for (size_t i = 0; i < commands.size(); ++i) out.push_back(read());
  return out;
}

std::string reply_text(const redisReply* r) {
  if (!r || !r->str) return "";
  return std::string(r->str, r->len);
}

bool is_error(const redisReply* r, const std::string& prefix) {
  return r && r->type == REDIS_REPLY_ERROR && reply_text(r).rfind(prefix, 0) == 0;
}

}  // namespace locomod
