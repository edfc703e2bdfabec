#include "server/jobs/campaign_service.h"

#include <cstdio>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "core/home.h"
#include "core/json_intake.h"
#include "core/weight_set_io.h"
#include "server/jobs/eval_service.h"
#include "server/jobs/storage_full.h"

namespace locomod {

namespace {

std::string database_in(const std::string& data_dir) {
  std::filesystem::create_directories(data_dir);
  return data_dir + "/locomod.db";
}

bool in_progress(const std::string& state) { return state == "queued" || state == "running"; }
bool dead(const std::string& state) { return state == "failed" || state == "cancelled" || state == "skipped"; }

}  // namespace

std::string step_job_id(const std::string& campaign, const std::string& step) {
  // FNV-1a, 64 bits: stable across builds and machines, unlike std::hash.
  uint64_t h = 14695981039346656037ull;
  for (const char c : campaign + "/" + step) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

CampaignService::CampaignService(JobService& jobs, const std::string& data_dir, EvalService* evals)
    : jobs_(jobs), evals_(evals), data_dir_(data_dir), store_(database_in(data_dir)), driver_([this] { drive(); }) {}

CampaignService::~CampaignService() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  driver_.join();
}

Campaign CampaignService::parse(const nlohmann::json& file, bool check_costs) const {
  const DefinitionReader inline_only = [](const std::string&, JobPaths&) -> nlohmann::json {
    throw std::runtime_error("a campaign sent to the server carries its files inline (`locomod submit` does that)");
  };
  const EvalLimits limits = evals_ ? evals_->limits() : EvalLimits{};
  return parse_campaign(file, "submitted campaign", jobs_.plugins(), JobPaths{{locomod_home()}, true, data_dir_},
                        inline_only, check_costs ? &limits : nullptr);
}

std::string CampaignService::submit(const nlohmann::json& file) {
  Campaign c = parse(file, true);
  const std::string id = new_job_id();  // the same form: an id names a job or a campaign
  store_.create(id, c.name, file);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    parsed_.emplace(id, std::move(c));
  }
  wake_.notify_all();
  return id;
}

const Campaign& CampaignService::campaign(const StoredCampaign& stored) {
  auto it = parsed_.find(stored.id);
  if (it == parsed_.end()) it = parsed_.emplace(stored.id, parse(stored.file, false)).first;
  return it->second;
}

nlohmann::json CampaignService::output(const std::string& campaign_id, const Campaign& c, const std::string& id) {
  const CampaignStep& step = *c.find(id);
  if (step.kind == StepKind::derive)
    return to_json(derive_weights(step, resolve_step(step, [&](const std::string& x) { return output(campaign_id, c, x); })));
  const auto file = jobs_.weights_file(step_job_id(campaign_id, id), "best_mean");
  if (!file) throw std::runtime_error("step '" + id + "' has no weights");
  return read_json_file(*file);
}

nlohmann::json CampaignService::advance(const StoredCampaign& stored, bool submit_ready) {
  const Campaign& c = campaign(stored);
  std::map<std::string, std::string> state;
  nlohmann::json steps = nlohmann::json::array();
  int done = 0;
  bool busy = false;
  std::string failures;  // "step 'x': why; ...": the campaign's error when it ends failed
  for (const CampaignStep& s : c.steps) {
    const bool inputs_done = std::all_of(s.after.begin(), s.after.end(), [&](const auto& a) { return state[a] == "done"; });
    const bool input_dead = std::any_of(s.after.begin(), s.after.end(), [&](const auto& a) { return dead(state[a]); });
    std::string st = input_dead ? "skipped" : "waiting", error;
    nlohmann::json job, eval;
    const std::string key = stored.id + "/" + s.id;
    if (const auto refused = refused_.find(key); refused != refused_.end()) {
      st = "failed";
      error = refused->second;
    } else if (s.kind == StepKind::derive) {
      if (inputs_done) st = "done";
    } else if (s.kind == StepKind::eval && !evals_) {
      st = "failed";
      error = "this server runs no evaluations";
    } else if (s.kind == StepKind::eval) {
      const std::string eid = step_job_id(stored.id, s.id);
      if (const auto summary = evals_->get(eid)) {
        st = to_string(summary->status);
        error = summary->error;
        eval = eid;
      } else if (inputs_done && submit_ready && stored.state == "running") {
        try {
          // A plan names a server job's best weights as "job:<id>" (docs/server.md).
          evals_->submit(resolve_step(s, [&](const std::string& x) { return "job:" + step_job_id(stored.id, x); }),
                         "campaign step " + s.id, eid);
          st = "queued";
          eval = eid;
        } catch (const StorageFull&) {
          throw;  // passing: the next pass tries again
        } catch (const std::exception& e) {
          st = "failed";
          error = refused_[key] = without_server_folders(e.what(), data_dir_);
        }
      }
    } else if (const std::string jid = step_job_id(stored.id, s.id); const auto summary = jobs_.get(jid)) {
      st = to_string(summary->status);
      error = summary->error;
      job = jid;
    } else if (inputs_done && submit_ready && stored.state == "running") {
      try {
        jobs_.submit(resolve_step(s, [&](const std::string& x) { return output(stored.id, c, x); }), jid);
        st = "queued";
        job = jid;
      } catch (const JobError& e) {
        st = "failed";
        for (const std::string& p : e.problems()) error += (error.empty() ? "" : "; ") + p;
        refused_[key] = error;
      }
    }
    state[s.id] = st;
    if (st == "failed")
      failures += (failures.empty() ? "" : "; ") + std::string("step '") + s.id + "': " +
                  (error.empty() ? "failed" : error);
    done += st == "done";
    busy = busy || in_progress(st) || (st == "waiting" && inputs_done);
    steps.push_back({{"id", s.id}, {"kind", to_string(s.kind)}, {"state", st}, {"after", s.after}, {"job", job},
                     {"eval", eval}, {"error", error}});
  }
  std::string campaign_state = stored.state, campaign_error = stored.error;
  if (submit_ready && stored.state == "running" && !busy) {
    campaign_state = done == static_cast<int>(c.steps.size()) ? "done" : "failed";
    if (campaign_state == "failed") campaign_error = failures.empty() ? "a step was cancelled" : failures;
    store_.set_state(stored.id, campaign_state, campaign_error);
    spdlog::info("campaign {}: {} ({} of {} steps done)", stored.id, campaign_state, done, c.steps.size());
  }
  return {{"id", stored.id},       {"name", stored.name},  {"state", campaign_state},  {"error", campaign_error},
          {"steps", steps},        {"steps_done", done},   {"steps_total", c.steps.size()},
          {"created", stored.created}, {"updated", stored.updated}};
}

std::optional<nlohmann::json> CampaignService::status(const std::string& id) {
  const auto stored = store_.get(id);
  if (!stored) return std::nullopt;
  std::lock_guard<std::mutex> lock(mutex_);
  return advance(*stored, false);
}

nlohmann::json CampaignService::list() {
  nlohmann::json out = nlohmann::json::array();
  std::lock_guard<std::mutex> lock(mutex_);
  for (const StoredCampaign& stored : store_.list()) {
    nlohmann::json s = advance(stored, false);
    s.erase("steps");
    out.push_back(std::move(s));
  }
  return out;
}

bool CampaignService::cancel(const std::string& id) {
  const auto stored = store_.get(id);
  if (!stored) return false;
  if (stored->state == "running") store_.set_state(id, "cancelled");
  std::vector<std::string> ids;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const CampaignStep& s : campaign(*stored).steps) ids.push_back(step_job_id(id, s.id));
  }
  for (const std::string& jid : ids) {
    if (const auto job = jobs_.get(jid); job && !is_final(job->status)) jobs_.cancel(jid);
    if (const auto eval = evals_ ? evals_->get(jid) : std::nullopt; eval && !is_final(eval->status)) evals_->cancel(jid);
  }
  return true;
}

bool CampaignService::remove(const std::string& id) {
  const auto stored = store_.get(id);
  if (!stored || !cancel(id)) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const CampaignStep& s : campaign(*stored).steps) {
    jobs_.remove(step_job_id(id, s.id));
    if (evals_) evals_->remove(step_job_id(id, s.id));
  }
  parsed_.erase(id);
  for (auto it = refused_.lower_bound(id + "/"); it != refused_.end() && it->first.rfind(id + "/", 0) == 0;)
    it = refused_.erase(it);
  return store_.remove(id);
}

void CampaignService::drive() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    lock.unlock();
    std::vector<StoredCampaign> running;
    for (StoredCampaign& s : store_.list())
      if (s.state == "running") running.push_back(std::move(s));
    lock.lock();
    for (const StoredCampaign& stored : running) {
      try {
        advance(stored, true);
      } catch (const StorageFull& e) {
        spdlog::warn("campaign {}: waits for room to store: {}", stored.id, e.what());  // the next pass tries again
      } catch (const std::exception& e) {
        store_.set_state(stored.id, "failed", without_server_folders(e.what(), data_dir_));
        spdlog::error("campaign {}: failed: {}", stored.id, e.what());
      }
    }
    wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stopping_; });
  }
}

}  // namespace locomod
