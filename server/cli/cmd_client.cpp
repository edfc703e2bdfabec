// `locomod submit|jobs|evals|status|cancel|weights|delete --server URL`: the job server's API from
// the shell. A job id or an evaluation id may be given to status, cancel and delete.
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstring>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <thread>

#include "core/atomic_file.h"
#include "core/json_fields.h"
#include "core/json_intake.h"
#include "server/campaigns/campaign.h"
#include "server/cli/commands.h"
#include "server/jobs/api_client.h"

namespace locomod::cli {

namespace {

struct ClientOptions {
  std::string server;
  std::string token;
  std::string job_file;
  std::string id;
  std::string kind = "best_mean";
  std::string out;
  bool json = false;
  bool wait = false;
};

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

std::string server_url(const ClientOptions& o) {
  return o.server.empty() ? env_or("LOCOMOD_SERVER", "http://127.0.0.1:8080") : o.server;
}

ApiClient connect(const ClientOptions& o) {
  return ApiClient(server_url(o), o.token.empty() ? env_or("LOCOMOD_TOKEN", "") : o.token);
}

std::string number(const nlohmann::json& x, const char* format = "%.4f") {
  if (!x.is_number()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, format, x.get<double>());
  return buf;
}

/// "45 s", "3 min 05 s", "2 h 03 min": a time left a person reads at a glance.
std::string duration(const nlohmann::json& seconds) {
  if (!seconds.is_number()) return "-";
  const long s = std::lround(seconds.get<double>());
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, s / 60 % 60);
  return buf;
}

/// Seconds since the epoch as local date and time, "2026-12-17 22:14:05".
std::string clock_time(const nlohmann::json& epoch_s) {
  if (!epoch_s.is_number()) return "-";
  const std::time_t t = static_cast<std::time_t>(epoch_s.get<double>());
  std::tm local{};
  localtime_r(&t, &local);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &local);
  return buf;
}

constexpr const char* kJobRow = "%-20s  %-9s  %9s  %10s  %10s  %8s  %13s  %-19s  %s\n";

void print_header() {
  std::printf(kJobRow, "ID", "STATE", "ITERATION", "MEAN", "BEST MEAN", "SIGMA", "LEFT", "UPDATED", "NAME");
}

void print_job(const nlohmann::json& j) {
  const std::string iteration = std::to_string(j["iteration"].get<int>()) + "/" + std::to_string(j["iterations"].get<int>());
  std::printf(kJobRow, j["id"].get<std::string>().c_str(), j["state"].get<std::string>().c_str(), iteration.c_str(),
              number(j["mean_reward"]).c_str(), number(j["best_mean_reward"]).c_str(), number(j["sigma"]).c_str(),
              duration(j["time_left_s"]).c_str(), clock_time(j["updated"]).c_str(), j["name"].get<std::string>().c_str());
  if (!j["error"].get<std::string>().empty()) std::printf("  error: %s\n", j["error"].get<std::string>().c_str());
}

/// One line per iteration the job made since the last look, as `locomod train` prints them.
void print_progress(const nlohmann::json& j) {
  std::fprintf(stderr, "%s iteration %3d/%d  reward mean %8s  best mean %8s  sigma %s  %s left\n",
               j["name"].get<std::string>().c_str(), j["iteration"].get<int>(), j["iterations"].get<int>(),
               number(j["mean_reward"]).c_str(), number(j["best_mean_reward"]).c_str(), number(j["sigma"]).c_str(),
               duration(j["time_left_s"]).c_str());
}

void show(const nlohmann::json& j, bool json) {
  if (json) return (void)std::printf("%s\n", j.dump(2).c_str());
  print_header();
  print_job(j);
}

constexpr const char* kStepRow = "  %-20s  %-9s  %-21s  %s\n";

/// A campaign and a line per step: its state, its job and what went wrong.
void print_campaign(const nlohmann::json& c) {
  std::printf("campaign %s '%s': %s, %d of %d steps done, updated %s\n", c["id"].get<std::string>().c_str(),
              c["name"].get<std::string>().c_str(), c["state"].get<std::string>().c_str(), c["steps_done"].get<int>(),
              c["steps_total"].get<int>(), clock_time(c["updated"]).c_str());
  if (!c.contains("steps")) return;
  std::printf(kStepRow, "STEP", "STATE", "JOB", "ERROR");
  for (const auto& s : c["steps"])
    std::printf(kStepRow, s["id"].get<std::string>().c_str(), s["state"].get<std::string>().c_str(),
                s["job"].is_string() ? s["job"].get<std::string>().c_str() : "-", s["error"].get<std::string>().c_str());
}

/// A campaign file goes to POST /campaigns with its job files inline; --wait prints every
/// change of a step's state.
void submit_campaign(const ClientOptions& o, ApiClient& api) {
  const std::string id = api.post("/campaigns", inline_campaign_file(o.job_file).dump())["id"];
  std::printf("%s\n", id.c_str());
  std::fflush(stdout);
  if (!o.wait) return;
  std::map<std::string, std::string> shown;
  for (;;) {
    const nlohmann::json c = api.get("/campaigns/" + id);
    for (const auto& s : c["steps"])
      if (shown[s["id"]] != s["state"]) {
        shown[s["id"]] = s["state"];
        std::fprintf(stderr, "campaign %s: %s %s (%d/%d done)\n", id.c_str(), s["id"].get<std::string>().c_str(),
                     s["state"].get<std::string>().c_str(), c["steps_done"].get<int>(), c["steps_total"].get<int>());
      }
    if (c["state"] != "running") {
      if (o.json) std::printf("%s\n", c.dump(2).c_str());
      else print_campaign(c);
      if (c["state"] != "done") throw std::runtime_error("campaign " + id + " " + c["state"].get<std::string>());
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  }
}

constexpr const char* kEvalRow = "%-21s  %-9s  %13s  %-19s  %s\n";

void print_eval_header() { std::printf(kEvalRow, "ID", "STATE", "ROLLOUTS", "UPDATED", "NAME"); }

/// One evaluation's row, its error, and the links of its report once it is done.
void print_eval(const nlohmann::json& e, const std::string& server) {
  const std::string rollouts = std::to_string(e["done"].get<int>()) + "/" + std::to_string(e["total"].get<int>());
  std::printf(kEvalRow, e["id"].get<std::string>().c_str(), e["state"].get<std::string>().c_str(), rollouts.c_str(),
              clock_time(e["updated"]).c_str(), e["name"].get<std::string>().c_str());
  if (!e["error"].get<std::string>().empty()) std::printf("  error: %s\n", e["error"].get<std::string>().c_str());
  if (e.contains("report"))
    for (const char* kind : {"html", "json", "csv"})
      std::printf("  report.%s: %s%s\n", kind, server.c_str(), e["report"][kind].get<std::string>().c_str());
}

void show_eval(const nlohmann::json& e, const ClientOptions& o) {
  if (o.json) return (void)std::printf("%s\n", e.dump(2).c_str());
  print_eval_header();
  print_eval(e, server_url(o));
}

/// Shows what `answer` gives for the job of that id, or else for the evaluation of that id.
void job_or_eval(const ClientOptions& o, const std::function<nlohmann::json(ApiClient&, const std::string&)>& answer) {
  ApiClient api = connect(o);
  try {
    return show(answer(api, "/jobs/" + o.id), o.json);
  } catch (const ApiError& e) {
    if (e.status() != 404) throw;
  }
  show_eval(answer(api, "/evals/" + o.id), o);
}

/// `submit PLAN.json`: the evaluation's id, and with --wait a line whenever rollouts finished,
/// then its row and the links of its report.
void submit_eval(const ClientOptions& o, const nlohmann::json& plan) {
  ApiClient api = connect(o);
  // The file's name as given, which report.json names the plan by, as `locomod eval` does.
  std::string query;
  for (const unsigned char c : o.job_file) {
    char buf[4];
    std::snprintf(buf, sizeof buf, std::isalnum(c) || std::strchr("-._~/", c) ? "%c" : "%%%02X", c);
    query += buf;
  }
  const std::string id = api.post("/evals?path=" + query, plan.dump())["id"];
  std::printf("%s\n", id.c_str());
  std::fflush(stdout);
  if (!o.wait) return;
  for (int shown = -1;;) {
    const nlohmann::json e = api.get("/evals/" + id);
    const std::string state = e["state"];
    if (e["done"].get<int>() > shown) {
      shown = e["done"].get<int>();
      std::fprintf(stderr, "%s rollouts %d/%d  %s\n", e["name"].get<std::string>().c_str(), shown,
                   e["total"].get<int>(), state.c_str());
    }
    if (state == "done" || state == "failed" || state == "cancelled") {
      show_eval(e, o);
      if (state != "done") throw std::runtime_error("evaluation " + id + " " + state);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

void submit(const ClientOptions& o) {
  const nlohmann::json file = read_json_file(o.job_file);
  const std::string format =
      file.is_object() && file.contains("format") && file["format"].is_string() ? file["format"].get<std::string>() : "";
  if (format == "locomod.eval") return submit_eval(o, file);
  ApiClient api = connect(o);
  if (format == "locomod.campaign") return submit_campaign(o, api);
  const std::string id = api.post("/jobs", file.dump())["id"];
  std::printf("%s\n", id.c_str());
  std::fflush(stdout);  // the id comes first, before any progress line on stderr
  if (!o.wait) return;
  for (int shown = 0;;) {
    const nlohmann::json j = api.get("/jobs/" + id);
    const std::string state = j["state"];
    if (j["iteration"].get<int>() > shown) {
      shown = j["iteration"].get<int>();
      print_progress(j);
    }
    if (state == "done" || state == "failed" || state == "cancelled") {
      show(j, o.json);
      if (state != "done") throw std::runtime_error("job " + id + " " + state);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
}

void jobs(const ClientOptions& o) {
  const nlohmann::json all = connect(o).get("/jobs");
  if (o.json) return show(all, true);
  print_header();
  for (const auto& j : all["jobs"]) print_job(j);
}

void campaigns(const ClientOptions& o) {
  ApiClient api = connect(o);
  const nlohmann::json answer = o.id.empty() ? api.get("/campaigns") : api.get("/campaigns/" + o.id);
  if (o.json) return (void)std::printf("%s\n", answer.dump(2).c_str());
  if (!o.id.empty()) return print_campaign(answer);
  for (const auto& c : answer["campaigns"]) print_campaign(c);
}

void evals(const ClientOptions& o) {
  const nlohmann::json all = connect(o).get("/evals");
  if (o.json) return (void)std::printf("%s\n", all.dump(2).c_str());
  print_eval_header();
  for (const auto& e : all["evals"]) print_eval(e, server_url(o));
}

void weights(const ClientOptions& o) {
  const nlohmann::json w = connect(o).get("/jobs/" + o.id + "/weights/" + o.kind);
  if (o.out.empty()) std::printf("%s\n", w.dump(2).c_str());
  else write_file_atomically(o.out, w.dump(2) + "\n");
}

CLI::App* command(CLI::App& app, const std::string& name, const std::string& help,
                  const std::shared_ptr<ClientOptions>& o) {
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->add_option("--server", o->server, "Job server URL (default: $LOCOMOD_SERVER or http://127.0.0.1:8080)");
  cmd->add_option("--token", o->token, "Bearer token (default: $LOCOMOD_TOKEN)");
  return cmd;
}

}  // namespace

void register_client(CLI::App& app) {
  auto o = std::make_shared<ClientOptions>();
  CLI::App* sub = command(app, "submit", "Submit a training job, an evaluation plan or a campaign to a job server; prints its id", o);
  sub->add_option("file", o->job_file,
                  "Job file as `locomod train` takes, plan as `locomod eval` takes, or campaign as `locomod campaign` takes")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_flag("--wait", o->wait,
                "Wait until it ends, with progress lines on stderr (a campaign: per step change), and print its state");
  sub->add_flag("--json", o->json, "With --wait: print the final state as JSON");
  sub->callback([o] { submit(*o); });

  CLI::App* list = command(app, "jobs", "List the jobs of a job server", o);
  list->add_flag("--json", o->json, "Print the server's JSON answer");
  list->callback([o] { jobs(*o); });

  CLI::App* ev = command(app, "evals", "List the evaluations of a job server, with their report links", o);
  ev->add_flag("--json", o->json, "Print the server's JSON answer");
  ev->callback([o] { evals(*o); });

  CLI::App* status = command(app, "status", "State and progress of one job (rewards, sigma, time left) or evaluation", o);
  status->add_option("id", o->id, "Job or evaluation id")->required();
  status->add_flag("--json", o->json, "Print the server's JSON answer");
  status->callback([o] { job_or_eval(*o, [](ApiClient& api, const std::string& at) { return api.get(at); }); });

  CLI::App* cancel = command(app, "cancel", "Cancel a queued or running job or evaluation", o);
  cancel->add_option("id", o->id, "Job or evaluation id")->required();
  cancel->callback(
      [o] { job_or_eval(*o, [](ApiClient& api, const std::string& at) { return api.post(at + "/cancel"); }); });

  CLI::App* camp = command(app, "campaigns", "List a job server's campaigns, or show one with its steps", o);
  camp->add_option("id", o->id, "Campaign id (default: list them all)");
  camp->add_flag("--json", o->json, "Print the server's JSON answer");
  camp->callback([o] { campaigns(*o); });

  CLI::App* w = command(app, "weights", "Fetch a weight set of a job", o);
  w->add_option("id", o->id, "Job id")->required();
  w->add_option("kind,--kind", o->kind, "latest, best_mean or best_max")
      ->check(CLI::IsMember({"latest", "best_mean", "best_max"}))
      ->capture_default_str();
  w->add_option("--out", o->out, "Write to this file (atomically) instead of stdout");
  w->callback([o] { weights(*o); });

  CLI::App* del = command(
      app, "delete", "Delete a job with its weight files or an evaluation with its report (cancelled first)", o);
  del->add_option("id", o->id, "Job or evaluation id")->required();
  del->callback([o] {
    ApiClient api = connect(*o);
    nlohmann::json deleted;
    try {
      deleted = api.del("/jobs/" + o->id);
    } catch (const ApiError& e) {
      if (e.status() != 404) throw;
      deleted = api.del("/evals/" + o->id);
    }
    std::printf("deleted %s\n", deleted["deleted"].get<std::string>().c_str());
  });
}

}  // namespace locomod::cli
