// The campaigns table of the job database: what was submitted and whether it still runs. The
// state of each step is not stored: it is the state of the job the step made, whose id follows
// from the campaign's and the step's (step_job_id), so a restart finds every job again.
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/jobs/sqlite_db.h"
#include "server/jobs/store_table.h"

namespace locomod {

/// A campaign as stored: running until every step is done, one failed for good, or it is
/// cancelled.
struct StoredCampaign {
  std::string id, name;
  nlohmann::json file;  // the campaign as submitted, its jobs inline
  std::string state;    // "running" | "done" | "failed" | "cancelled"
  std::string error;
  double created = 0, updated = 0;  // Unix seconds
};

/// All access to the campaigns table (its own connection to locomod.db); unfinished() lists the
/// running campaigns. Thread-safe.
class CampaignStore : public StoreTable<StoredCampaign> {
 public:
  explicit CampaignStore(const std::string& path);

  void create(const std::string& id, const std::string& name, const nlohmann::json& file);
  void set_state(const std::string& id, const std::string& state, const std::string& error = "");
};

/// What GET /campaigns filters (state), sorts and searches (name, id) by.
const ListSchema& campaign_list_schema();

}  // namespace locomod
