#include "server/training/run_directory.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/weight_set_io.h"

namespace locomod {

RunDirectory::RunDirectory(std::string folder, const TrainingJob& job, int continue_after)
    : folder_(std::move(folder)) {
  std::filesystem::create_directories(folder_);
  write_file_atomically(folder_ + "/job.json", to_json(job).dump(2) + "\n");
  const std::string log = folder_ + "/log.csv";
  if (continue_after > 0) {
    // The log may hold a row past the state (a stop between the two writes): keep the header
    // and the rows of the iterations the state includes.
    std::ifstream in(log);
    std::string kept, line;
    for (int rows = 0; rows <= continue_after && std::getline(in, line); ++rows) kept += line + "\n";
    write_file_atomically(log, kept);
    header_written_ = !kept.empty();
  }
  log_.open(log, continue_after > 0 ? std::ios::app : std::ios::trunc);
  if (!log_) throw std::runtime_error(folder_ + "/log.csv: cannot write");
}

void RunDirectory::iteration_done(const TrainingRun& run, const IterationRecord& r) {
  if (!header_written_) {
    log_ << "iteration,sigma,reward_mean,reward_max,reward_min,failures";
    for (const std::string& t : r.term_names) log_ << ',' << t << "_mean," << t << "_max," << t << "_min";
    if (run.has_holdout()) log_ << ",holdout_mean,holdout_failures,holdout_successes";
    log_ << '\n';
    header_written_ = true;
  }
  char buf[64];
  const auto num = [&](double x) {
    std::snprintf(buf, sizeof buf, "%.9g", x);
    return std::string(buf);
  };
  log_ << r.iteration << ',' << num(r.sigma) << ',' << num(r.mean) << ',' << num(r.max) << ',' << num(r.min) << ','
       << r.failures;
  for (size_t t = 0; t < r.term_names.size(); ++t)
    log_ << ',' << num(r.term_mean[t]) << ',' << num(r.term_max[t]) << ',' << num(r.term_min[t]);
  if (r.holdout) log_ << ',' << num(r.holdout->mean) << ',' << r.holdout->failures << ',' << r.holdout->successes;
  else if (run.has_holdout()) log_ << ",,,";  // an iteration between held-out scores
  log_ << '\n';
  log_.flush();
  write_weight_set(folder_ + "/latest.json", run.latest());
  write_weight_set(folder_ + "/best_mean.json", run.best_mean());
  write_weight_set(folder_ + "/best_max.json", run.best_max());
  if (const std::optional<WeightSet> held = run.best_holdout()) write_weight_set(folder_ + "/best_holdout.json", *held);
  write_file_atomically(folder_ + "/state.json", run.state().dump() + "\n");
}

}  // namespace locomod
