#include <catch2/catch.hpp>

#include <hiredis/hiredis.h>

#include "process_support.h"
#include "server/cluster/redis_connection.h"

using namespace locomod;

TEST_CASE("redis url: host, port and database - bad ones named", "[redis_connection]") {
  const RedisAddress a = parse_redis_url("redis://10.0.0.5:6380/3");
  CHECK(a.host == "10.0.0.5");
  CHECK(a.port == 6380);
  CHECK(a.db == 3);
  const RedisAddress b = parse_redis_url("localhost");
  CHECK(b.host == "localhost");
  CHECK(b.port == 6379);
  CHECK(b.db == 0);
  CHECK(parse_redis_url("redis://").host == "127.0.0.1");
  CHECK_THROWS_WITH(parse_redis_url("redis://h:port"), Catch::Contains("redis://h:port") && Catch::Contains("port"));
  CHECK_THROWS_WITH(parse_redis_url("redis://h:70000"), Catch::Contains("port"));
  CHECK_THROWS_WITH(parse_redis_url("http://h:1"), Catch::Contains("redis://"));
  CHECK_THROWS_WITH(parse_redis_url("redis://user:pw@h:1"), Catch::Contains("password"));
  CHECK_THROWS_WITH(parse_redis_url("redis://h:1/x"), Catch::Contains("database"));
}

TEST_CASE("redis connection: a server that is not there is named in the error", "[redis_connection]") {
  const std::string url = "redis://127.0.0.1:" + std::to_string(test::free_port());
  CHECK_THROWS_WITH(RedisConnection(url, 1.0), Catch::Contains(url));
  CHECK_THROWS_AS(RedisConnection(url, 1.0), RedisIoError);  // retryable, unlike an error reply
}

TEST_CASE("redis connection: commands, pipelines and error replies", "[redis_connection]") {
  const std::string url = test::redis_for_tests(1);
  LOCOMOD_SKIP_WITHOUT_REDIS(url);
  RedisConnection redis(url);
  redis.command({"SET", "k", std::string("a\0b", 3)});
  CHECK(reply_text(redis.command({"GET", "k"}).get()) == std::string("a\0b", 3));
  const std::vector<RedisReply> replies = redis.pipeline({{"INCR", "n"}, {"INCR", "n"}, {"LPUSH", "k", "x"}});
  CHECK(replies[1]->integer == 2);
  CHECK(is_error(replies[2].get(), "WRONGTYPE"));  // a pipeline returns error replies
  CHECK_THROWS_WITH(redis.command({"LPUSH", "k", "x"}), Catch::Contains("WRONGTYPE"));  // command() throws them
  CHECK(redis.command({"GET", "missing"})->type == REDIS_REPLY_NIL);
}
