// The routes of the HTTP API, one resource per file; http_api.cpp registers them in order.
#pragma once

#include <chrono>
#include <functional>
#include <string>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "server/jobs/event_hub.h"
#include "server/jobs/job_service.h"

namespace locomod {

class CampaignService;
class EvalService;

/// What GET /jobs/{id} answers: state, iteration, rewards, sigma and an estimate of time left.
nlohmann::json to_json(const JobSummary& job);
/// A line of GET /jobs/{id}/log: {"time", "level", "text"}.
nlohmann::json to_json(const JobLogLine& line);

/// One event as the GET /events stream carries it: "id:", "event:" and one "data:" line.
std::string sse_message(const ServerEvent& e);
/// JobService callbacks that publish to `hub`: "job" with the job's summary (or {"id",
/// "deleted": true}), "iteration" with {"job": id, "point": one element of its curve} and "log"
/// with {"job": id, "line": one line of its log}.
JobEvents job_events_for(EventHub& hub);

namespace http {

/// POST /jobs, POST /jobs/check, GET /jobs, GET /jobs/{id}, its /curve, /log, /job and
/// /weights/{kind}, POST /jobs/{id}/cancel, DELETE /jobs/{id}, GET /plugins, GET /health.
void add_job_routes(httplib::Server& s, JobService& jobs);
/// POST /campaigns, GET /campaigns, GET /campaigns/{id}, POST /campaigns/{id}/cancel,
/// DELETE /campaigns/{id}.
void add_campaign_routes(httplib::Server& s, CampaignService& campaigns);
/// GET /events: a text/event-stream of the hub's events, with a comment line after each
/// `heartbeat` of silence (proxies and browsers close a connection that stays silent).
void add_event_routes(httplib::Server& s, EventHub& hub, std::chrono::milliseconds heartbeat = std::chrono::seconds(15));
/// GET /workers: {"executor": "redis", "workers": heartbeats()} or, without heartbeats, the
/// local pool's {"executor": "local", "threads", "workers": []}.
void add_worker_routes(httplib::Server& s, JobService& jobs, std::function<nlohmann::json()> heartbeats);
/// GET /: the dashboard page (dashboard_page.h).
void add_dashboard_routes(httplib::Server& s);

/// POST /evals, GET /evals, GET /evals/{id}, its report.{html,json,csv} and recordings/, POST
/// /evals/{id}/cancel, DELETE /evals/{id}, POST /jobs/{id}/evaluate.
void add_eval_routes(httplib::Server& s, EvalService& evals);

}  // namespace http
}  // namespace locomod
