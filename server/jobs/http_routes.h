// The routes of the HTTP API, one resource per file; http_api.cpp registers them in order.
#pragma once

#include <nlohmann/json.hpp>

#include <httplib.h>

#include "server/jobs/job_service.h"

namespace locomod {

class CampaignService;
class EvalService;

/// What GET /jobs/{id} answers: state, iteration, rewards, sigma and an estimate of time left.
nlohmann::json to_json(const JobSummary& job);

namespace http {

/// POST /jobs, GET /jobs, GET /jobs/{id}, its /curve and /weights/{kind}, POST /jobs/{id}/cancel,
/// DELETE /jobs/{id}, GET /plugins, GET /health.
void add_job_routes(httplib::Server& s, JobService& jobs);
/// POST /campaigns, GET /campaigns, GET /campaigns/{id}, POST /campaigns/{id}/cancel,
/// DELETE /campaigns/{id}.
void add_campaign_routes(httplib::Server& s, CampaignService& campaigns);

/// POST /evals, GET /evals, GET /evals/{id}, its report.{html,json,csv} and recordings/, POST
/// /evals/{id}/cancel, DELETE /evals/{id}, POST /jobs/{id}/evaluate.
void add_eval_routes(httplib::Server& s, EvalService& evals);

}  // namespace http
}  // namespace locomod
