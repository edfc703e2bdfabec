// The weight files of the server's jobs: <root>/<job>/{latest,best_mean,best_max}.json, and
// best_holdout.json for a job scored on held-out seeds.
#pragma once

#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "server/training/training_run.h"

namespace locomod {

/// Writes each job's weight sets atomically, in a background thread so that the fsyncs
/// stay off a training iteration's path. Only the newest version of a job is kept pending: the
/// files are derived from the database and regenerated from it on start.
class WeightFiles {
 public:
  explicit WeightFiles(std::string root);
  ~WeightFiles();  // writes what is pending
  WeightFiles(const WeightFiles&) = delete;
  WeightFiles& operator=(const WeightFiles&) = delete;

  /// Queues the run's current weight sets, replacing any older ones pending for the job.
  void write_later(const TrainingRun& run);
  /// Writes the run's weight sets before returning (and drops older pending ones); StorageFull
  /// when a write failed with its file system full.
  void write_now(const TrainingRun& run);
  /// Drops the job's pending writes and deletes its folder.
  void remove(const std::string& job_id);
  /// The file of a weight set; kind is one of kinds() (else invalid_argument).
  std::string path(const std::string& job_id, const std::string& kind) const;
  /// The weight sets a job may have: "latest, best_mean, best_max, best_holdout".
  static const char* kinds();
  static bool is_kind(const std::string& kind);

 private:
  struct Sets {
    WeightSet latest, best_mean, best_max;
    std::optional<WeightSet> best_holdout;
  };
  static Sets sets_of(const TrainingRun& run);
  void write(const std::string& job_id, const Sets& sets) const;
  void work();

  std::string root_;
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::map<std::string, Sets> pending_;
  std::set<std::string> writing_;  // jobs whose files are being written right now
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace locomod
