#include "server/training/training_run.h"

#include <algorithm>
#include <stdexcept>

#include "core/weight_set_io.h"

namespace locomod {

namespace {
std::vector<double> as_vector(const WeightSet& w) { return {w.weights.begin(), w.weights.end()}; }

PibbConfig pibb_config(const TrainingJob& job) {
  PibbConfig c;
  c.rollouts = job.rollouts;
  c.sigma = job.noise;
  c.decay = job.decay;
  c.seed = job.seed;
  const std::vector<std::string>& groups = job.initial.joint_groups;
  if (job.learn.size() < groups.size()) {
    c.noise_scale.assign(job.initial.weights.size(), 0.0);
    for (size_t g = 0; g < groups.size(); ++g)
      if (std::count(job.learn.begin(), job.learn.end(), groups[g]))
        std::fill_n(c.noise_scale.begin() + g * kKernels, kKernels, 1.0);
  }
  return c;
}

nlohmann::json best_json(const std::vector<double>& w, int iteration, double reward, int failures) {
  return {{"weights", w}, {"iteration", iteration}, {"reward", reward}, {"failures", failures}};
}

/// The rewards of `outcomes` with each failed rollout (blown up, fell off the scene) ranked with
/// the worst sane one: it has no meaningful reward, so it neither attracts the update nor
/// poisons the normalisation. `sane` tells whether any rollout stayed sane.
std::vector<double> ranked_rewards(const std::vector<RolloutOutcome>& outcomes, int& failures, bool& sane) {
  double worst = 0;
  sane = false;
  for (const RolloutOutcome& o : outcomes)
    if (o.failure.empty()) {
      worst = sane ? std::min(worst, o.reward.total) : o.reward.total;
      sane = true;
    }
  std::vector<double> rewards(outcomes.size());
  failures = 0;
  for (size_t k = 0; k < outcomes.size(); ++k) {
    failures += !outcomes[k].failure.empty();
    rewards[k] = outcomes[k].failure.empty() ? outcomes[k].reward.total : worst;
  }
  return rewards;
}

HoldoutScore holdout_score(const std::vector<RolloutOutcome>& outcomes) {
  HoldoutScore s;
  bool sane = false;
  const std::vector<double> rewards = ranked_rewards(outcomes, s.failures, sane);
  s.rollouts = static_cast<int>(outcomes.size());
  for (double r : rewards) s.mean += r / rewards.size();
  for (const RolloutOutcome& o : outcomes)
    s.successes += o.failure.empty() && o.metrics.reached_goal && !o.metrics.fell;
  return s;
}

/// Whether an iteration with this mean and these failures beats `best`: the fewest failed
/// rollouts first, then the best mean (a failed rollout counts as the worst sane one, so an
/// iteration where most failed can show a high mean: with one sane rollout the mean is its reward).
/// With `successes` (held-out scores) the most rollouts at the goal come before both: on a scene
/// with a goal that is what the candidate is for, and a pipe run's held-out failures picked an
/// iteration with 1 of 8 at the goal over one with 4 (docs/results-advanced.md).
template <typename Best>
bool beats(const Best& best, double mean, int failures, int successes = 0) {
  if (best.iteration < 0) return true;
  if (successes != best.successes) return successes > best.successes;
  return failures < best.failures || (failures == best.failures && mean > best.reward);
}
}  // namespace

TrainingRun::TrainingRun(std::string job_id, TrainingJob job)
    : id_(std::move(job_id)), job_(std::move(job)), pibb_(as_vector(job_.initial), pibb_config(job_)) {
  // A run's seed may differ from its job file's (`train --runs`): check it again.
  if (const std::string why = holdout_overlap(job_); !why.empty())
    throw std::invalid_argument("job '" + job_.name + "': " + why);
}

TrainingRun TrainingRun::resume(std::string job_id, TrainingJob job, const nlohmann::json& state) {
  TrainingRun run(std::move(job_id), std::move(job));
  run.pibb_ = Pibb::from_state(state.at("pibb"));
  const auto read_best = [&](const char* key, Best& b) {
    const nlohmann::json& j = state.at(key);
    b.weights = j.at("weights").get<std::vector<double>>();
    b.iteration = j.at("iteration").get<int>();
    b.reward = j.at("reward").get<double>();
    b.failures = j.value("failures", 0);  // absent in states written before it was kept
    b.successes = j.value("successes", 0);
  };
  read_best("best_mean", run.best_mean_);
  read_best("best_max", run.best_max_);
  if (state.contains("best_holdout")) read_best("best_holdout", run.best_holdout_);
  run.last_mean_ = state.at("last_mean").get<double>();
  return run;
}

std::vector<RolloutTask> TrainingRun::tasks() {
  if (finished()) throw std::logic_error("training job " + id_ + " has finished");
  pending_ = pibb_.ask();
  std::vector<RolloutTask> out(pending_.size());
  for (size_t k = 0; k < out.size(); ++k)
    out[k] = {id_, pibb_.iteration(), static_cast<int>(k), pending_[k],
              job_.training_seed(pibb_.iteration(), static_cast<int>(k))};
  // The held-out rollouts go with the iteration's own, so that they run in parallel and an
  // abandoned iteration drops both; they follow at k >= K.
  if (job_.holdout_due(pibb_.iteration()))
    for (const uint64_t seed : job_.holdout.seeds)
      out.push_back({id_, pibb_.iteration(), static_cast<int>(out.size()), pibb_.theta(), seed});
  return out;
}

namespace {

/// Each reward term's mean, max and min over the rollouts that did not fail, named as the first
/// of them names them.
void add_term_statistics(const std::vector<RolloutOutcome>& outcomes, IterationRecord& rec) {
  for (const RolloutOutcome& o : outcomes)
    if (o.failure.empty()) {
      for (const auto& term : o.reward.terms) rec.term_names.push_back(term.first);
      break;
    }
  const size_t n_terms = rec.term_names.size();
  rec.term_mean.assign(n_terms, 0);
  rec.term_max.assign(n_terms, -1e300);
  rec.term_min.assign(n_terms, 1e300);
  int sane = 0;
  for (const RolloutOutcome& o : outcomes) {
    if (!o.failure.empty() || o.reward.terms.size() != n_terms) continue;
    ++sane;
    for (size_t t = 0; t < n_terms; ++t) {
      const double v = o.reward.terms[t].second;
      rec.term_mean[t] += v;
      rec.term_max[t] = std::max(rec.term_max[t], v);
      rec.term_min[t] = std::min(rec.term_min[t], v);
    }
  }
  for (double& m : rec.term_mean) m = sane ? m / sane : 0;
}

}  // namespace

IterationRecord TrainingRun::complete(std::vector<RolloutOutcome> outcomes) {
  if (pending_.empty()) throw std::logic_error("complete() without tasks()");
  const size_t held = job_.holdout_due(pibb_.iteration()) ? job_.holdout.seeds.size() : 0;
  if (outcomes.size() != pending_.size() + held)
    throw std::invalid_argument("expected " + std::to_string(pending_.size() + held) + " outcomes, got " +
                                std::to_string(outcomes.size()));
  IterationRecord rec;
  rec.iteration = pibb_.iteration();
  rec.sigma = pibb_.sigma();
  if (held) {
    rec.holdout = holdout_score({outcomes.end() - long(held), outcomes.end()});
    outcomes.resize(pending_.size());
    if (beats(best_holdout_, rec.holdout->mean, rec.holdout->failures, rec.holdout->successes))
      best_holdout_ = {pibb_.theta(), rec.iteration, rec.holdout->mean, rec.holdout->failures,
                       rec.holdout->successes};
  }

  bool any_sane = false;
  const std::vector<double> rewards = ranked_rewards(outcomes, rec.failures, any_sane);

  rec.mean = 0;
  rec.max = rewards[0];
  rec.min = rewards[0];
  size_t best_k = 0;
  for (size_t k = 0; k < rewards.size(); ++k) {
    rec.mean += rewards[k] / rewards.size();
    if (rewards[k] > rec.max) rec.max = rewards[k], best_k = k;
    rec.min = std::min(rec.min, rewards[k]);
  }
  add_term_statistics(outcomes, rec);

  if (beats(best_mean_, rec.mean, rec.failures)) best_mean_ = {pibb_.theta(), rec.iteration, rec.mean, rec.failures};
  if (any_sane && (best_max_.iteration < 0 || rec.max > best_max_.reward))
    best_max_ = {pending_[best_k], rec.iteration, rec.max, rec.failures};

  last_mean_ = rec.mean;
  pibb_.tell(rewards);
  pending_.clear();
  rec.theta = pibb_.theta();
  rec.outcomes = std::move(outcomes);
  return rec;
}

nlohmann::json TrainingRun::state() const {
  nlohmann::json j = {
      {"pibb", pibb_.state()},
      {"best_mean", best_json(best_mean_.weights, best_mean_.iteration, best_mean_.reward, best_mean_.failures)},
      {"best_max", best_json(best_max_.weights, best_max_.iteration, best_max_.reward, best_max_.failures)},
      {"last_mean", last_mean_}};
  // Only a job with held-out seeds has one: the states of other jobs stay as they were.
  if (has_holdout()) {
    j["best_holdout"] =
        best_json(best_holdout_.weights, best_holdout_.iteration, best_holdout_.reward, best_holdout_.failures);
    j["best_holdout"]["successes"] = best_holdout_.successes;
  }
  return j;
}

WeightSet TrainingRun::weight_set(const std::vector<double>& w, int iteration, double reward) const {
  WeightSet out = job_.learned_set(w);
  // The job's name, not the run's id: a set learned on the job server, in a campaign or by
  // `locomod train` is then the same file.
  out.provenance = {job_.name, iteration, reward, job_.seed, LOCOMOD_VERSION};
  return out;
}

WeightSet TrainingRun::latest() const { return weight_set(pibb_.theta(), pibb_.iteration(), last_mean_); }
WeightSet TrainingRun::best_mean() const {
  return weight_set(best_mean_.weights.empty() ? pibb_.theta() : best_mean_.weights, best_mean_.iteration,
                    best_mean_.reward);
}
std::optional<WeightSet> TrainingRun::best_holdout() const {
  if (best_holdout_.iteration < 0) return std::nullopt;
  return weight_set(best_holdout_.weights, best_holdout_.iteration, best_holdout_.reward);
}
WeightSet TrainingRun::best_max() const {
  return weight_set(best_max_.weights.empty() ? pibb_.theta() : best_max_.weights, best_max_.iteration,
                    best_max_.reward);
}

RunProgress run_progress(const TrainingRun& run) {
  return {run.id(), run.iteration(), run.sigma(), run.best_mean().provenance.reward, run.best_max().provenance.reward,
          run.state()};
}

}  // namespace locomod
