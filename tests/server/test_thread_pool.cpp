#include <atomic>
#include <catch2/catch.hpp>
#include <condition_variable>
#include <stdexcept>

#include "server/execution/thread_pool.h"

using namespace locomod;

TEST_CASE("run_all runs every function once and returns when all are done") {
  ThreadPool pool(2);
  CHECK(pool.threads() == 2);
  std::vector<int> hits(50, 0);
  std::vector<std::function<void()>> fns;
  for (int& h : hits) fns.push_back([&h] { ++h; });
  pool.run_all(fns);
  CHECK(std::count(hits.begin(), hits.end(), 1) == 50);
}

TEST_CASE("run_all rethrows a task's exception after the others finished") {
  ThreadPool pool(2);
  std::atomic<int> ran{0};
  std::vector<std::function<void()>> fns(10, [&] { ++ran; });
  fns[3] = [] { throw std::runtime_error("task 3 broke"); };
  CHECK_THROWS_WITH(pool.run_all(fns), "task 3 broke");
  CHECK(ran == 9);
}

TEST_CASE("withdraw drops only the caller's tasks that have not started") {
  ThreadPool pool(1);
  std::mutex m;
  std::condition_variable cv;
  bool release = false;
  int mine = 0, other = 0;
  const int me = 0, them = 0;
  // The single worker blocks on the first task, so everything after it stays queued.
  pool.submit(&them, [&] {
    std::unique_lock<std::mutex> lock(m);
    cv.wait(lock, [&] { return release; });
  });
  for (int i = 0; i < 3; ++i) pool.submit(&me, [&] { ++mine; });
  pool.submit(&them, [&] { ++other; });
  CHECK(pool.withdraw(&me) == 3);
  {
    std::lock_guard<std::mutex> lock(m);
    release = true;
  }
  cv.notify_all();
  pool.run_all({});       // an empty batch returns at once
  pool.run_all({[] {}});  // FIFO: this runs after the queued task of `them`
  CHECK(mine == 0);
  CHECK(other == 1);
}
