// One blocking connection to a Redis server (hiredis), with errors as exceptions.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

struct redisContext;
struct redisReply;

namespace locomod {

/// Host, port and database of a redis://host[:port][/db] URL (also accepts host[:port]).
struct RedisAddress {
  std::string host = "127.0.0.1";
  int port = 6379;
  int db = 0;
};
/// Throws std::invalid_argument naming the URL and what is wrong with it.
RedisAddress parse_redis_url(const std::string& url);

/// The connection itself failed (refused, lost, timed out), as opposed to an error reply.
class RedisIoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A reply owned by the caller; null pointer never escapes command().
struct RedisReplyDeleter {
  void operator()(redisReply* r) const;
};
using RedisReply = std::unique_ptr<redisReply, RedisReplyDeleter>;

/// Not thread-safe: one per thread. Throws RedisIoError naming the server on I/O errors and
/// std::runtime_error on error replies, so a lost server is noticed at the next command.
class RedisConnection {
 public:
  /// `timeout_s` bounds connecting and every read, so it must exceed any BLOCK time used.
  explicit RedisConnection(const std::string& url, double timeout_s = 10.0);
  ~RedisConnection();
  RedisConnection(const RedisConnection&) = delete;
  RedisConnection& operator=(const RedisConnection&) = delete;

  RedisReply command(const std::vector<std::string>& args);
  /// Sends several commands in one round trip; returns their replies in order (error replies
  /// are returned, not thrown).
  std::vector<RedisReply> pipeline(const std::vector<std::vector<std::string>>& commands);

  const std::string& url() const { return url_; }

 private:
  void append(const std::vector<std::string>& args);
  RedisReply read();
  [[noreturn]] void fail(const std::string& what) const;

  std::string url_;
  redisContext* ctx_ = nullptr;
};

/// Reply helpers: the text of a string/status reply ("" for nil), and whether it is an error
/// reply starting with `prefix` (e.g. "BUSYGROUP").
std::string reply_text(const redisReply* r);
bool is_error(const redisReply* r, const std::string& prefix = "");

}  // namespace locomod
