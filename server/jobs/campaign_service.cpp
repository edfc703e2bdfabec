#include "server/jobs/campaign_service.h"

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

constexpr const char* kCampaignWork = "campaign";
/// How soon a campaign that found no room to store is moved on again.
constexpr double kStorageRetrySeconds = 1;

// A paused job waits for room and goes on: its campaign is not over.
bool in_progress(const std::string& state) { return state == "queued" || state == "running" || state == "paused"; }
bool dead(const std::string& state) { return state == "failed" || state == "cancelled" || state == "skipped"; }

}  // namespace

std::string step_job_id(const std::string& campaign, const std::string& step) {
  return derived_id(IdKind::job, campaign + "/" + step, campaign);
}

std::string step_eval_id(const std::string& campaign, const std::string& step) {
  return derived_id(IdKind::eval, campaign + "/" + step, campaign);
}

CampaignService::CampaignService(JobService& jobs, const std::string& data_dir, EvalService* evals)
    : jobs_(jobs),
      evals_(evals),
      data_dir_(data_dir),
      store_(database_in(data_dir)),
      lane_(jobs_.pool().add_lane(
          kCampaignWork, 1, kStorageRetrySeconds, [this](const std::string& id, const RunControl&) { return move_on(id); },
          {{}, [this](const std::string& kind, const std::string&) {
             if (kind != kCampaignWork) queue_running();  // a step's job or evaluation may have ended
           }})) {
  queue_running();
}

void CampaignService::queue_running() {
  try {
    for (const std::string& id : store_.unfinished()) jobs_.pool().queue(kCampaignWork, id);
  } catch (const std::exception& e) {
    // The database busy, say: the campaigns go on at the next job's or evaluation's end.
    spdlog::warn("campaigns: cannot read the running ones: {}", e.what());
  }
}

CampaignService::~CampaignService() = default;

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
  const std::string id = new_id(IdKind::campaign);
  store_.create(id, c.name, file);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    parsed_.emplace(id, std::move(c));
  }
  jobs_.pool().queue(kCampaignWork, id);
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
  const auto file = jobs_.weights_file(step_job_id(campaign_id, id), step_weights_kind(step));
  if (!file) throw std::runtime_error("step '" + id + "' has no weights");
  return read_json_file(*file);
}

nlohmann::json CampaignService::advance(const StoredCampaign& stored, bool submit_ready) {
  const Campaign& c = campaign(stored);
  const bool submitting = submit_ready && stored.state == "running";
  std::map<std::string, std::string> state;
  nlohmann::json steps = nlohmann::json::array();
  int done = 0;
  bool busy = false;
  std::string failures;  // "step 'x': why; ...": the campaign's error when it ends failed
  for (const CampaignStep& s : c.steps) {
    const bool inputs_done = std::all_of(s.after.begin(), s.after.end(), [&](const auto& a) { return state[a] == "done"; });
    const bool input_dead = std::any_of(s.after.begin(), s.after.end(), [&](const auto& a) { return dead(state[a]); });
    StepView v = step(stored, c, s, inputs_done, submitting && inputs_done);
    if (v.state.empty()) v.state = input_dead ? "skipped" : "waiting";
    state[s.id] = v.state;
    if (v.state == "failed")
      failures += (failures.empty() ? "" : "; ") + std::string("step '") + s.id + "': " +
                  (v.error.empty() ? "failed" : v.error);
    done += v.state == "done";
    busy = busy || in_progress(v.state) || (v.state == "waiting" && inputs_done);
    steps.push_back({{"id", s.id}, {"kind", to_string(s.kind)}, {"state", v.state}, {"after", s.after},
                     {"job", v.job}, {"eval", v.eval}, {"error", v.error}});
  }
  const auto [campaign_state, campaign_error] = conclude(stored, submitting && !busy, done, c.steps.size(), failures);
  return {{"id", stored.id},       {"name", stored.name},  {"state", campaign_state},  {"error", campaign_error},
          {"steps", steps},        {"steps_done", done},   {"steps_total", c.steps.size()},
          {"created", stored.created}, {"updated", stored.updated}};
}

CampaignService::StepView CampaignService::step(const StoredCampaign& stored, const Campaign& c,
                                                const CampaignStep& s, bool inputs_done, bool ready) {
  if (const auto refused = refused_.find(stored.id + "/" + s.id); refused != refused_.end())
    return {"failed", refused->second, {}, {}};
  if (s.kind == StepKind::derive) return {inputs_done ? "done" : "", "", {}, {}};
  if (s.kind == StepKind::eval && !evals_) return {"failed", "this server runs no evaluations", {}, {}};
  if (s.kind == StepKind::eval) return eval_step(stored, s, ready);
  return job_step(stored, c, s, ready);
}

CampaignService::StepView CampaignService::eval_step(const StoredCampaign& stored, const CampaignStep& s, bool ready) {
  const std::string eid = step_eval_id(stored.id, s.id);
  if (const auto summary = evals_->get(eid)) return {to_string(summary->status), summary->error, {}, eid};
  if (!ready) return {};
  try {
    // A plan names a server job's best weights as "job:<id>" (docs/server.md).
    evals_->submit(resolve_step(s, [&](const std::string& x) { return "job:" + step_job_id(stored.id, x); }),
                   "campaign step " + s.id, eid);
    return {"queued", "", {}, eid};
  } catch (const StorageFull&) {
    throw;  // passing: the next pass tries again
  } catch (const std::exception& e) {
    return {"failed", refused_[stored.id + "/" + s.id] = without_server_folders(e.what(), data_dir_), {}, {}};
  }
}

CampaignService::StepView CampaignService::job_step(const StoredCampaign& stored, const Campaign& c,
                                                    const CampaignStep& s, bool ready) {
  const std::string jid = step_job_id(stored.id, s.id);
  if (const auto summary = jobs_.get(jid)) return {to_string(summary->status), summary->error, jid, {}};
  if (!ready) return {};
  try {
    jobs_.submit(resolve_step(s, [&](const std::string& x) { return output(stored.id, c, x); }), jid,
                 {stored.id, s.id});
    return {"queued", "", jid, {}};
  } catch (const JobError& e) {
    std::string error;
    for (const std::string& p : e.problems()) error += (error.empty() ? "" : "; ") + p;
    return {"failed", refused_[stored.id + "/" + s.id] = error, {}, {}};
  }
}

std::pair<std::string, std::string> CampaignService::conclude(const StoredCampaign& stored, bool over, int done,
                                                              size_t steps, const std::string& failures) {
  if (!over) return {stored.state, stored.error};
  const std::string state = done == static_cast<int>(steps) ? "done" : "failed";
  const std::string error = state == "done" ? "" : failures.empty() ? "a step was cancelled" : failures;
  store_.set_state(stored.id, state, error);
  spdlog::info("campaign {}: {} ({} of {} steps done)", stored.id, state, done, steps);
  return {state, error};
}

std::optional<nlohmann::json> CampaignService::status(const std::string& id) {
  const auto stored = store_.get(id);
  if (!stored) return std::nullopt;
  std::lock_guard<std::mutex> lock(mutex_);
  return advance(*stored, false);
}

nlohmann::json CampaignService::list() { return list(ListQuery{}).rows; }

ListPage<nlohmann::json> CampaignService::list(const ListQuery& q) {
  const ListPage<StoredCampaign> page = store_.query(q);
  ListPage<nlohmann::json> out{{}, page.total};
  std::lock_guard<std::mutex> lock(mutex_);
  for (const StoredCampaign& stored : page.rows) {
    nlohmann::json s = advance(stored, false);
    s.erase("steps");
    out.rows.push_back(std::move(s));
  }
  return out;
}

bool CampaignService::cancel(const std::string& id) {
  const auto stored = store_.get(id);
  if (!stored) return false;
  if (stored->state == "running") store_.set_state(id, "cancelled");
  std::vector<std::string> steps;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const CampaignStep& s : campaign(*stored).steps) steps.push_back(s.id);
  }
  for (const std::string& step : steps) {
    const std::string jid = step_job_id(id, step), eid = step_eval_id(id, step);
    if (const auto job = jobs_.get(jid); job && !is_final(job->status)) jobs_.cancel(jid);
    if (const auto eval = evals_ ? evals_->get(eid) : std::nullopt; eval && !is_final(eval->status)) evals_->cancel(eid);
  }
  return true;
}

bool CampaignService::remove(const std::string& id) {
  const auto stored = store_.get(id);
  if (!stored || !cancel(id)) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const CampaignStep& s : campaign(*stored).steps) {
    jobs_.remove(step_job_id(id, s.id));
    if (evals_) evals_->remove(step_eval_id(id, s.id));
  }
  parsed_.erase(id);
  for (auto it = refused_.lower_bound(id + "/"); it != refused_.end() && it->first.rfind(id + "/", 0) == 0;)
    it = refused_.erase(it);
  return store_.remove(id);
}

std::optional<std::string> CampaignService::move_on(const std::string& id) {
  const auto stored = store_.get(id);
  if (!stored || stored->state != "running") return std::nullopt;
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    advance(*stored, true);
  } catch (const StorageFull& e) {
    spdlog::warn("campaign {}: waits for room to store: {}", id, e.what());
    return std::string(e.what());
  } catch (const std::exception& e) {
    store_.set_state(id, "failed", without_server_folders(e.what(), data_dir_));
    spdlog::error("campaign {}: failed: {}", id, e.what());
  }
  return std::nullopt;
}

}  // namespace locomod
