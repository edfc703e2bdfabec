#include "server/jobs/weight_files.h"

#include <filesystem>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "core/weight_set_io.h"
#include "server/jobs/storage_full.h"

namespace locomod {

namespace fs = std::filesystem;

namespace {

/// Less room than this left after a failed write: the disk was full (ENOSPC does not survive
/// write_file_atomically's message; a weight set is a few kB).
constexpr std::uintmax_t kFullBelowBytes = 1 << 20;

}  // namespace

WeightFiles::WeightFiles(std::string root) : root_(std::move(root)), thread_([this] { work(); }) {
  fs::create_directories(root_);
}

WeightFiles::~WeightFiles() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

const char* WeightFiles::kinds() { return "latest, best_mean, best_max, best_holdout"; }

bool WeightFiles::is_kind(const std::string& kind) {
  return kind == "latest" || kind == "best_mean" || kind == "best_max" || kind == "best_holdout";
}

WeightFiles::Sets WeightFiles::sets_of(const TrainingRun& run) {
  return {run.latest(), run.best_mean(), run.best_max(), run.best_holdout()};
}

std::string WeightFiles::path(const std::string& job_id, const std::string& kind) const {
  if (!is_kind(kind)) throw std::invalid_argument("unknown weight set '" + kind + "' (known: " + kinds() + ")");
  return root_ + "/" + job_id + "/" + kind + ".json";
}

void WeightFiles::write(const std::string& job_id, const Sets& s) const {
  try {
    fs::create_directories(root_ + "/" + job_id);
    write_weight_set(path(job_id, "latest"), s.latest);
    write_weight_set(path(job_id, "best_mean"), s.best_mean);
    write_weight_set(path(job_id, "best_max"), s.best_max);
    if (s.best_holdout) write_weight_set(path(job_id, "best_holdout"), *s.best_holdout);
  } catch (const std::exception& e) {
    std::error_code ec;
    const fs::space_info room = fs::space(root_, ec);
    if (!ec && room.available < kFullBelowBytes) throw StorageFull(e.what());
    throw;
  }
}

void WeightFiles::write_later(const TrainingRun& run) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_[run.id()] = sets_of(run);
  }
  wake_.notify_one();
}

void WeightFiles::write_now(const TrainingRun& run) {
  std::unique_lock<std::mutex> lock(mutex_);
  pending_.erase(run.id());
  // The writer may hold an older version of this job: let it finish so ours lands last.
  idle_.wait(lock, [&] { return !writing_.count(run.id()); });
  writing_.insert(run.id());
  lock.unlock();
  try {
    write(run.id(), sets_of(run));
  } catch (...) {
    lock.lock();
    writing_.erase(run.id());
    idle_.notify_all();
    throw;
  }
  lock.lock();
  writing_.erase(run.id());
  idle_.notify_all();
}

void WeightFiles::remove(const std::string& job_id) {
  std::unique_lock<std::mutex> lock(mutex_);
  pending_.erase(job_id);
  idle_.wait(lock, [&] { return !writing_.count(job_id); });
  fs::remove_all(root_ + "/" + job_id);
}

void WeightFiles::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stopping_ || !pending_.empty(); });
    if (pending_.empty()) return;
    const auto next = pending_.begin();
    const std::string id = next->first;
    const Sets sets = std::move(next->second);
    pending_.erase(next);
    writing_.insert(id);
    lock.unlock();
    try {
      write(id, sets);
    } catch (const std::exception& e) {
      // The database still holds these weights; the next iteration or a restart rewrites them.
      spdlog::warn("weight files of job {}: {}", id, e.what());
    }
    lock.lock();
    writing_.erase(id);
    idle_.notify_all();
  }
}

}  // namespace locomod
